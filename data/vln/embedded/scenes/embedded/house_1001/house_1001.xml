<mujoco model="house_1001">
  <compiler angle="radian" texturedir="../textures"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.42 0.42 0.42" diffuse="0.30 0.30 0.30" specular="0 0 0"/>
  </visual>
  <default>
    <default class="vis"><geom contype="0" conaffinity="0"/></default>
    <default class="col"><geom contype="1" conaffinity="1"/></default>
  </default>
  <asset>
    <texture name="wood" type="2d" file="wood.png"/>
    <texture name="tiles" type="2d" file="tiles.png"/>
    <texture name="carpet" type="2d" file="carpet.png"/>
    <texture name="stone" type="2d" file="stone.png"/>
    <material name="paint" specular="0.1"/>
    <material name="lamp" emission="0.8" rgba="1 0.98 0.85 1"/>
    <material name="floor_wood" texture="wood" texrepeat="0.50 0.50" texuniform="true"/>
    <material name="floor_dark wood" texture="wood" texrepeat="0.50 0.50" texuniform="true"/>
    <material name="floor_tiles" texture="tiles" texrepeat="1.00 1.00" texuniform="true"/>
    <material name="floor_blue tiles" texture="tiles" texrepeat="1.00 1.00" texuniform="true"/>
    <material name="floor_carpet" texture="carpet" texrepeat="1.00 1.00" texuniform="true"/>
    <material name="floor_green carpet" texture="carpet" texrepeat="1.00 1.00" texuniform="true"/>
    <material name="floor_stone" texture="stone" texrepeat="0.50 0.50" texuniform="true"/>
    <texture name="pic_astronaut" type="2d" file="pic_astronaut.png"/>
    <material name="pic_astronaut" texture="pic_astronaut"/>
    <texture name="pic_chelsea" type="2d" file="pic_chelsea.png"/>
    <material name="pic_chelsea" texture="pic_chelsea"/>
    <texture name="pic_coffee" type="2d" file="pic_coffee.png"/>
    <material name="pic_coffee" texture="pic_coffee"/>
    <texture name="pic_rocket" type="2d" file="pic_rocket.png"/>
    <material name="pic_rocket" texture="pic_rocket"/>
    <texture name="pic_camera" type="2d" file="pic_camera.png"/>
    <material name="pic_camera" texture="pic_camera"/>
    <texture name="pic_logo" type="2d" file="pic_logo.png"/>
    <material name="pic_logo" texture="pic_logo"/>
    <texture name="pic_moon" type="2d" file="pic_moon.png"/>
    <material name="pic_moon" texture="pic_moon"/>
    <texture name="pic_clock" type="2d" file="pic_clock.png"/>
    <material name="pic_clock" texture="pic_clock"/>
  </asset>
  <worldbody>
    <light name="sun" pos="9.307 10.292 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="9.307 10.292 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="9.307 10.292 2.520" size="9.407 10.392 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="9.307 0.000 1.250" size="9.357 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="9.307 20.585 1.250" size="9.357 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 10.292 1.250" size="0.050 10.342 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="18.614 10.292 1.250" size="0.050 10.342 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.347 4.506 1.250" size="0.397 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.295 4.506 1.250" size="2.650 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="8.917 4.506 1.250" size="1.072 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="13.751 4.506 1.250" size="2.861 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="18.088 4.506 1.250" size="0.576 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.178 9.375 1.250" size="1.228 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="6.409 9.375 1.250" size="3.102 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="13.284 9.375 1.250" size="2.872 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="17.860 9.375 1.250" size="0.804 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.529 11.499 1.250" size="1.579 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="5.757 11.499 1.250" size="1.748 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="10.605 11.499 1.250" size="2.200 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="15.183 11.499 1.250" size="1.478 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="18.113 11.499 1.250" size="0.551 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="0.798 15.710 1.250" size="0.848 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="4.609 15.710 1.250" size="2.064 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="9.386 15.710 1.250" size="1.813 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="13.736 15.710 1.250" size="1.637 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="17.468 15.710 1.250" size="1.195 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.144 0.843 1.250" size="0.050 0.893 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="4.144 3.596 1.250" size="0.050 0.960 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="8.938 1.214 1.250" size="0.050 1.264 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_1" type="box" pos="8.938 3.967 1.250" size="0.050 0.589 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="13.274 2.253 1.250" size="0.050 2.303 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="5.547 5.385 1.250" size="0.050 0.929 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_1" type="box" pos="5.547 8.320 1.250" size="0.050 1.105 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="12.119 6.106 1.250" size="0.050 1.650 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_1" type="box" pos="12.119 9.040 1.250" size="0.050 0.385 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.962 13.604 1.250" size="0.050 2.156 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="9.764 11.928 1.250" size="0.050 0.479 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_1" type="box" pos="9.764 14.533 1.250" size="0.050 1.227 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="14.584 13.604 1.250" size="0.050 2.156 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="3.974 18.147 1.250" size="0.050 2.487 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="8.243 18.147 1.250" size="0.050 2.487 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="13.471 17.236 1.250" size="0.050 1.577 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_1" type="box" pos="13.471 20.174 1.250" size="0.050 0.461 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="2.327 9.375 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.387 9.375 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.857 9.375 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.431 9.375 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.491 9.375 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.961 9.375 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.076 9.375 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.136 9.375 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.606 9.375 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.029 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.089 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.559 11.499 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.425 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.485 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.955 11.499 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.725 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.785 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.255 11.499 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.581 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.641 11.499 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.111 11.499 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.566 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.626 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.096 15.710 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.593 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.653 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.123 15.710 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.119 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.179 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.649 15.710 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.293 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.353 15.710 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.823 15.710 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.665 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.725 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.195 4.506 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.866 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.926 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.396 4.506 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.909 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.969 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.439 4.506 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.532 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.592 4.506 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.062 4.506 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.144 1.656 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.144 2.716 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.144 2.186 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.938 2.397 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.938 3.457 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.938 2.927 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.547 6.234 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.547 7.294 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.547 6.764 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.119 7.675 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.119 8.735 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.119 8.205 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.764 12.326 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.764 13.386 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.764 12.856 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.471 18.733 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.471 19.793 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.471 19.263 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.072 2.253 0.001" size="2.072 2.253 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.072 2.253 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.072 0.053 1.250" size="2.022 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.337 4.453 1.250" size="0.287 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="2.929 4.453 1.250" size="1.164 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.253 1.250" size="0.003 2.203 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.091 0.833 1.250" size="0.003 0.783 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.091 3.606 1.250" size="0.003 0.850 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 2.253 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 2.253 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="6.541 2.253 0.001" size="2.397 2.253 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.541 2.253 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.541 0.053 1.250" size="2.347 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.510 4.453 1.250" size="1.316 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.427 4.453 1.250" size="0.461 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.197 0.833 1.250" size="0.003 0.783 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.197 3.606 1.250" size="0.003 0.850 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.885 1.204 1.250" size="0.003 1.154 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.885 3.977 1.250" size="0.003 0.479 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="6.541 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.541 0.070 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="8.868 1.204 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.868 1.204 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="11.106 2.253 0.001" size="2.168 2.253 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.106 2.253 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.106 0.053 1.250" size="2.118 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="9.428 4.453 1.250" size="0.441 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.117 4.453 1.250" size="1.108 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.991 1.204 1.250" size="0.003 1.154 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.991 3.977 1.250" size="0.003 0.479 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.221 2.253 1.250" size="0.003 2.203 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.106 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.106 0.070 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
      <geom class="vis" group="1" type="box" pos="13.204 2.253 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.204 2.253 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="15.944 2.253 0.001" size="2.670 2.253 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.944 2.253 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.944 0.053 1.250" size="2.620 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.908 4.453 1.250" size="1.584 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.098 4.453 1.250" size="0.466 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="13.327 2.253 1.250" size="0.003 2.203 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.561 2.253 1.250" size="0.003 2.203 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.908 4.436 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.908 4.436 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="2.774 6.940 0.001" size="2.774 2.435 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.774 6.940 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.337 4.559 1.250" size="0.287 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.631 4.559 1.250" size="1.866 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="1.168 9.322 1.250" size="1.118 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.462 9.322 1.250" size="1.035 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.940 1.250" size="0.003 2.385 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="5.494 5.375 1.250" size="0.003 0.819 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="5.494 8.330 1.250" size="0.003 0.995 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 6.940 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 6.940 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="1.168 9.305 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.168 9.305 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="8.833 6.940 0.001" size="3.286 2.435 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.833 6.940 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.212 4.559 1.250" size="0.614 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.917 4.559 1.250" size="0.952 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.539 4.559 1.250" size="0.530 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.494 9.322 1.250" size="1.897 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.300 9.322 1.250" size="0.769 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.600 5.375 1.250" size="0.003 0.819 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.600 8.330 1.250" size="0.003 0.995 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.066 6.096 1.250" size="0.003 1.540 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.066 9.050 1.250" size="0.003 0.275 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.049 6.096 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.049 6.096 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="15.366 6.940 0.001" size="3.247 2.435 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.366 6.940 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.330 4.559 1.250" size="2.162 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.098 4.559 1.250" size="0.466 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.102 9.322 1.250" size="1.934 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.870 9.322 1.250" size="0.694 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.172 6.096 1.250" size="0.003 1.540 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.172 9.050 1.250" size="0.003 0.275 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.561 6.940 1.250" size="0.003 2.385 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="9.307 10.437 0.001" size="9.307 1.062 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.307 10.437 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.168 9.428 1.250" size="1.118 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="6.409 9.428 1.250" size="2.982 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.284 9.428 1.250" size="2.752 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.870 9.428 1.250" size="0.694 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="1.519 11.446 1.250" size="1.469 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.757 11.446 1.250" size="1.628 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.605 11.446 1.250" size="2.080 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.183 11.446 1.250" size="1.358 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.123 11.446 1.250" size="0.441 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.437 1.250" size="0.003 1.012 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.561 10.437 1.250" size="0.003 1.012 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="2.481 13.604 0.001" size="2.481 2.106 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.481 13.604 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.519 11.552 1.250" size="1.469 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.520 11.552 1.250" size="0.391 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.788 15.657 1.250" size="0.738 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="3.789 15.657 1.250" size="1.123 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.604 1.250" size="0.003 2.056 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.909 13.604 1.250" size="0.003 2.056 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.892 13.604 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.892 13.604 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="7.363 13.604 0.001" size="2.401 2.106 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.363 13.604 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.198 11.552 1.250" size="1.186 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="9.119 11.552 1.250" size="0.595 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.783 15.657 1.250" size="0.771 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.704 15.657 1.250" size="1.010 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.015 13.604 1.250" size="0.003 2.056 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="9.711 11.918 1.250" size="0.003 0.369 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="9.711 14.543 1.250" size="0.003 1.117 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="12.174 13.604 0.001" size="2.410 2.106 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.174 13.604 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.249 11.552 1.250" size="1.435 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="14.179 11.552 1.250" size="0.354 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.447 15.657 1.250" size="0.632 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.376 15.657 1.250" size="1.157 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.817 11.918 1.250" size="0.003 0.369 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.817 14.543 1.250" size="0.003 1.117 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="14.531 13.604 1.250" size="0.003 2.056 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="16.599 13.604 0.001" size="2.015 2.106 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.599 13.604 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.588 11.552 1.250" size="0.954 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.123 11.552 1.250" size="0.441 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="14.943 15.657 1.250" size="0.310 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="17.478 15.657 1.250" size="1.085 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="14.637 13.604 1.250" size="0.003 2.056 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.561 13.604 1.250" size="0.003 2.056 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="14.654 13.604 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.654 13.604 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
      <geom class="vis" group="1" type="box" pos="17.478 15.640 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.478 15.640 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="1.987 18.147 0.001" size="1.987 2.437 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.987 18.147 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.788 15.763 1.250" size="0.738 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.295 15.763 1.250" size="0.629 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="1.987 20.532 1.250" size="1.937 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 18.147 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.921 18.147 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="6.108 18.147 0.001" size="2.134 2.437 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.108 18.147 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.289 15.763 1.250" size="1.265 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="7.943 15.763 1.250" size="0.250 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="6.108 20.532 1.250" size="2.084 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.027 18.147 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.190 18.147 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="10.857 18.147 0.001" size="2.614 2.437 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.857 18.147 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.686 15.763 1.250" size="1.393 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.820 15.763 1.250" size="0.601 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.857 20.532 1.250" size="2.564 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.296 18.147 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.418 17.226 1.250" size="0.003 1.467 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.418 20.184 1.250" size="0.003 0.351 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="16.043 18.147 0.001" size="2.571 2.437 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.043 18.147 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.387 15.763 1.250" size="0.866 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.478 15.763 1.250" size="1.085 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.043 20.532 1.250" size="2.521 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="13.524 17.226 1.250" size="0.003 1.467 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="13.524 20.184 1.250" size="0.003 0.351 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.561 18.147 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="box" pos="0.868 0.350 0.600" size="0.500 0.250 0.600" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="0.868 0.350 0.600" size="0.500 0.250 0.600" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="0.868 0.610 0.300" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="0.868 0.610 0.600" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="0.868 0.610 0.900" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="cylinder" pos="3.545 0.400 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.545 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="3.545 0.400 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.545 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="cylinder" pos="3.505 4.206 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.505 4.206 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.505 4.206 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.505 4.206 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="4.544 3.785 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.544 3.785 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.544 3.785 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.544 3.785 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="6.940 0.350 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="6.940 0.350 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="6.940 0.610 0.500" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="box" pos="12.320 4.156 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="12.320 4.156 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="12.320 3.896 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="9.338 0.633 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.338 0.633 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.338 0.633 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.338 0.633 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="14.383 4.081 0.450" size="0.325 0.325 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="14.383 4.081 0.450" size="0.325 0.325 0.450" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="13.549 1.916 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.549 1.916 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="0.325 8.591 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="0.325 8.591 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="4.696 8.975 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.696 8.975 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.696 8.975 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.696 8.975 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="3.316 4.806 0.850" size="0.200 0.850" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.316 4.806 0.020" size="0.140 0.020" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.316 4.806 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.316 4.806 1.550" size="0.200 0.150" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="8.009 8.975 0.375" size="0.600 0.300 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="8.009 8.975 0.725" size="0.600 0.300 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="7.429 8.975 0.350" size="0.020 0.270 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="8.589 8.975 0.350" size="0.020 0.270 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="cylinder" pos="5.847 5.053 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.847 5.053 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.847 5.053 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.847 5.053 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="13.683 4.806 0.850" size="0.200 0.850" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.683 4.806 0.020" size="0.140 0.020" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.683 4.806 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.683 4.806 1.550" size="0.200 0.150" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="cylinder" pos="13.891 9.075 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.891 9.075 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.891 9.075 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.891 9.075 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="12.444 5.987 0.300" size="0.225 0.250 0.300" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="12.444 5.987 0.300" size="0.225 0.250 0.300" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="18.214 7.769 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.214 7.769 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="18.214 7.769 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.214 7.769 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="18.314 9.989 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.314 9.989 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.314 9.989 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.314 9.989 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="10.758 11.224 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.758 11.224 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="4.637 14.523 0.250" size="0.225 0.700 0.250" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="4.637 14.523 0.250" size="0.225 0.700 0.250" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="0.400 14.153 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 14.153 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 14.153 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 14.153 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="cylinder" pos="5.262 15.118 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.262 15.118 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.262 15.118 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.262 15.118 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="9.464 15.105 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.464 15.105 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.464 15.105 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.464 15.105 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="11.331 11.799 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.331 11.799 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.331 11.799 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.331 11.799 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="cylinder" pos="13.268 15.435 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.268 15.435 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="14.034 14.025 0.450" size="0.450 0.450 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="13.984 14.025 0.210" size="0.400 0.450 0.210" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="14.384 14.025 0.450" size="0.100 0.450 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="13.984 14.395 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.984 13.655 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="box" pos="14.909 12.217 0.300" size="0.225 0.250 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="14.909 12.217 0.300" size="0.225 0.250 0.300" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="18.214 13.723 0.375" size="0.300 0.600 0.375" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="18.214 13.723 0.725" size="0.300 0.600 0.025" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.214 14.303 0.350" size="0.270 0.020 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="18.214 13.143 0.350" size="0.270 0.020 0.350" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="14.909 13.993 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="14.909 13.993 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="0.300 20.160 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 20.160 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 20.160 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 20.160 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="3.674 16.321 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.674 16.321 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.674 16.321 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.674 16.321 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="2.517 20.060 0.400" size="0.950 0.425 0.400" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="2.517 20.010 0.210" size="0.950 0.375 0.210" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="2.517 20.385 0.400" size="0.950 0.100 0.400" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="1.647 20.010 0.300" size="0.080 0.375 0.300" rgba="0.096 0.496 0.160 1"/>
      <geom class="vis" group="1" type="box" pos="3.387 20.010 0.300" size="0.080 0.375 0.300" rgba="0.096 0.496 0.160 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="4.994 16.035 0.250" size="0.700 0.225 0.250" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="4.994 16.035 0.250" size="0.700 0.225 0.250" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="cylinder" pos="4.424 19.114 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.424 19.114 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.424 19.114 0.150" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.424 19.114 0.750" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="7.793 17.987 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.793 17.987 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.793 17.987 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.793 17.987 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="box" pos="8.568 19.075 0.250" size="0.225 0.700 0.250" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="8.568 19.075 0.250" size="0.225 0.700 0.250" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="cylinder" pos="11.157 20.185 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.157 20.185 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="11.157 20.185 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.157 20.185 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="8.743 16.710 0.375" size="0.400 0.650 0.375" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="8.743 16.710 0.725" size="0.400 0.650 0.025" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="8.403 16.120 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="9.083 16.120 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="8.403 17.300 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="9.083 17.300 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="18.289 17.158 0.300" size="0.225 0.250 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="18.289 17.158 0.300" size="0.225 0.250 0.300" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="box" pos="15.817 20.260 0.300" size="0.250 0.225 0.300" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="15.817 20.260 0.300" size="0.250 0.225 0.300" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="box" pos="14.021 17.558 0.450" size="0.450 0.450 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="14.071 17.558 0.210" size="0.400 0.450 0.210" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="13.671 17.558 0.450" size="0.100 0.450 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="14.071 17.188 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="14.071 17.928 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
