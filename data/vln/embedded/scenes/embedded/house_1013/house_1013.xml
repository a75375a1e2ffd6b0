<mujoco model="house_1013">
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
    <light name="sun" pos="10.792 9.990 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.792 9.990 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.792 9.990 2.520" size="10.892 10.090 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.792 0.000 1.250" size="10.842 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.792 19.979 1.250" size="10.842 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 9.990 1.250" size="0.050 10.040 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.585 9.990 1.250" size="0.050 10.040 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="1.501 4.482 1.250" size="1.551 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="6.318 4.482 1.250" size="2.367 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="11.599 4.482 1.250" size="2.014 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="16.039 4.482 1.250" size="1.526 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="20.050 4.482 1.250" size="1.585 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.759 8.659 1.250" size="1.809 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="5.270 8.659 1.250" size="0.802 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.395 8.659 1.250" size="2.424 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="15.667 8.659 1.250" size="2.949 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="20.575 8.659 1.250" size="1.060 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.458 10.609 1.250" size="0.508 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.633 10.609 1.250" size="2.767 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="10.697 10.609 1.250" size="2.397 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="16.200 10.609 1.250" size="2.206 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="20.470 10.609 1.250" size="1.164 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="1.217 15.816 1.250" size="1.267 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="4.819 15.816 1.250" size="1.435 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="10.611 15.816 1.250" size="3.457 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="16.677 15.816 1.250" size="1.709 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="20.460 15.816 1.250" size="1.174 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="5.702 2.241 1.250" size="0.050 2.291 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="10.499 2.241 1.250" size="0.050 2.291 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="16.670 0.857 1.250" size="0.050 0.907 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="16.670 3.598 1.250" size="0.050 0.934 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="5.216 6.570 1.250" size="0.050 2.139 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="10.955 6.570 1.250" size="0.050 2.139 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="16.647 5.208 1.250" size="0.050 0.777 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_1" type="box" pos="16.647 7.797 1.250" size="0.050 0.912 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.560 13.213 1.250" size="0.050 2.653 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="10.279 13.213 1.250" size="0.050 2.653 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="16.171 11.193 1.250" size="0.050 0.633 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_1" type="box" pos="16.171 14.296 1.250" size="0.050 1.570 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="5.157 17.898 1.250" size="0.050 2.132 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="11.263 16.896 1.250" size="0.050 1.129 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="11.263 19.477 1.250" size="0.050 0.552 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="16.211 16.374 1.250" size="0.050 0.608 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_1" type="box" pos="16.211 18.956 1.250" size="0.050 1.074 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="3.488 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.548 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.018 8.659 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.991 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.051 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.521 8.659 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.739 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.799 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.269 8.659 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.536 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.596 8.659 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.066 8.659 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.886 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.946 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.416 10.609 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.320 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.380 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.850 10.609 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.014 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.074 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.544 10.609 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.326 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.386 10.609 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.856 10.609 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.404 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.464 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.934 15.816 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.174 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.234 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.704 15.816 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.988 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.048 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.518 15.816 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.306 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.366 15.816 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.836 15.816 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.971 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.031 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.501 4.482 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.605 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.665 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.135 4.482 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.533 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.593 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.063 4.482 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.484 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.544 4.482 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.014 4.482 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.670 1.684 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.670 2.744 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.670 2.214 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.647 5.905 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.647 6.965 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.647 6.435 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.171 11.746 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.171 12.806 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.171 12.276 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.263 17.945 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.263 19.005 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.263 18.475 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.211 16.902 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.211 17.962 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.211 17.432 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.851 2.241 0.001" size="2.851 2.241 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.851 2.241 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.851 0.053 1.250" size="2.801 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="1.491 4.429 1.250" size="1.441 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.862 4.429 1.250" size="0.790 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.241 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.649 2.241 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.632 2.241 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.632 2.241 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="0.070 2.241 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 2.241 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="8.101 2.241 0.001" size="2.398 2.241 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.101 2.241 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.101 0.053 1.250" size="2.348 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.159 4.429 1.250" size="1.406 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="10.077 4.429 1.250" size="0.372 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.755 2.241 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="10.446 2.241 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="13.584 2.241 0.001" size="3.085 2.241 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.584 2.241 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.584 0.053 1.250" size="3.035 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.021 4.429 1.250" size="1.472 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.626 4.429 1.250" size="0.993 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="10.552 2.241 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.617 0.847 1.250" size="0.003 0.797 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.617 3.608 1.250" size="0.003 0.824 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.600 3.608 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.600 3.608 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="19.127 2.241 0.001" size="2.457 2.241 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.127 2.241 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.127 0.053 1.250" size="2.407 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="17.082 4.429 1.250" size="0.362 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.060 4.429 1.250" size="1.475 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.723 0.847 1.250" size="0.003 0.797 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.723 3.608 1.250" size="0.003 0.824 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.532 2.241 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="2.608 6.570 0.001" size="2.608 2.089 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.608 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.491 4.535 1.250" size="1.441 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.619 4.535 1.250" size="0.547 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="1.749 8.606 1.250" size="1.699 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.877 8.606 1.250" size="0.289 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.570 1.250" size="0.003 2.039 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="5.163 6.570 1.250" size="0.003 2.039 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="8.086 6.570 0.001" size="2.870 2.089 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.086 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.915 4.535 1.250" size="1.650 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.305 4.535 1.250" size="0.600 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.608 8.606 1.250" size="0.343 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.998 8.606 1.250" size="1.907 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.269 6.570 1.250" size="0.003 2.039 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.902 6.570 1.250" size="0.003 2.039 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="13.801 6.570 0.001" size="2.846 2.089 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.801 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.249 4.535 1.250" size="1.244 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="15.615 4.535 1.250" size="0.982 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.352 8.606 1.250" size="0.347 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.718 8.606 1.250" size="1.879 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.008 6.570 1.250" size="0.003 2.039 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.594 5.198 1.250" size="0.003 0.667 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.594 7.807 1.250" size="0.003 0.802 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.718 8.589 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.718 8.589 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="19.116 6.570 0.001" size="2.469 2.089 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.116 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.071 4.535 1.250" size="0.374 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="20.060 4.535 1.250" size="1.475 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="17.596 8.606 1.250" size="0.899 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="20.585 8.606 1.250" size="0.950 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.700 5.198 1.250" size="0.003 0.667 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.700 7.807 1.250" size="0.003 0.802 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.532 6.570 1.250" size="0.003 2.039 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.515 6.570 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.515 6.570 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="10.792 9.634 0.001" size="10.792 0.975 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.792 9.634 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.749 8.712 1.250" size="1.699 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.270 8.712 1.250" size="0.682 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.395 8.712 1.250" size="2.304 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.667 8.712 1.250" size="2.829 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.585 8.712 1.250" size="0.950 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.448 10.556 1.250" size="0.398 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.633 10.556 1.250" size="2.647 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.697 10.556 1.250" size="2.277 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.200 10.556 1.250" size="2.086 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.480 10.556 1.250" size="1.054 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.634 1.250" size="0.003 0.925 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.532 9.634 1.250" size="0.003 0.925 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.749 8.729 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.749 8.729 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="2.280 13.213 0.001" size="2.280 2.603 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.280 13.213 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.448 10.662 1.250" size="0.398 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.248 10.662 1.250" size="1.262 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.207 15.763 1.250" size="1.157 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.007 15.763 1.250" size="0.503 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.213 1.250" size="0.003 2.553 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.507 13.213 1.250" size="0.003 2.553 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.207 15.746 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.207 15.746 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="7.419 13.213 0.001" size="2.859 2.603 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.419 13.213 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.945 10.662 1.250" size="1.335 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.325 10.662 1.250" size="0.904 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.372 15.763 1.250" size="0.762 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="8.752 15.763 1.250" size="1.477 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.613 13.213 1.250" size="0.003 2.553 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.226 13.213 1.250" size="0.003 2.553 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.209 13.213 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.209 13.213 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="13.225 13.213 0.001" size="2.946 2.603 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.225 13.213 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.651 10.662 1.250" size="1.323 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.118 10.662 1.250" size="1.003 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.138 15.763 1.250" size="1.809 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.604 15.763 1.250" size="0.517 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.332 13.213 1.250" size="0.003 2.553 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.118 11.183 1.250" size="0.003 0.523 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.118 14.306 1.250" size="0.003 1.460 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="18.878 13.213 0.001" size="2.707 2.603 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.878 13.213 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.254 10.662 1.250" size="1.033 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.480 10.662 1.250" size="1.054 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="17.244 15.763 1.250" size="1.023 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.470 15.763 1.250" size="1.064 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.224 11.183 1.250" size="0.003 0.523 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.224 14.306 1.250" size="0.003 1.460 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="21.532 13.213 1.250" size="0.003 2.553 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.241 14.306 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.241 14.306 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="2.579 17.898 0.001" size="2.579 2.082 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.579 17.898 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.207 15.869 1.250" size="1.157 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.305 15.869 1.250" size="0.802 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="2.579 19.926 1.250" size="2.529 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 17.898 1.250" size="0.003 2.032 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.104 17.898 1.250" size="0.003 2.032 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="8.210 17.898 0.001" size="3.053 2.082 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.210 17.898 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.671 15.869 1.250" size="0.464 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.244 15.869 1.250" size="1.970 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.210 19.926 1.250" size="3.003 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.210 17.898 1.250" size="0.003 2.032 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.210 16.886 1.250" size="0.003 1.019 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.210 19.487 1.250" size="0.003 0.442 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.227 17.898 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.227 17.898 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="13.737 17.898 0.001" size="2.474 2.082 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.737 17.898 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.631 15.869 1.250" size="1.317 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="15.624 15.869 1.250" size="0.537 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="13.737 19.926 1.250" size="2.424 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.316 16.886 1.250" size="0.003 1.019 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.316 19.487 1.250" size="0.003 0.442 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.158 16.364 1.250" size="0.003 0.498 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.158 18.966 1.250" size="0.003 0.964 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="18.898 17.898 0.001" size="2.687 2.082 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.898 17.898 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.264 15.869 1.250" size="1.002 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="20.470 15.869 1.250" size="1.064 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="18.898 19.926 1.250" size="2.637 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.264 16.364 1.250" size="0.003 0.498 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.264 18.966 1.250" size="0.003 0.964 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="21.532 17.898 1.250" size="0.003 2.032 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.281 18.966 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.281 18.966 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="box" pos="5.352 2.858 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="5.352 2.858 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="5.092 2.858 0.500" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="2.612 0.300 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="2.612 0.300 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="2.612 0.510 0.380" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="2.612 0.510 0.760" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="2.612 0.510 1.140" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="2.612 0.510 1.520" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="box" pos="0.400 2.504 0.375" size="0.300 0.600 0.375" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="0.400 2.504 0.725" size="0.300 0.600 0.025" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="0.400 1.924 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="0.400 3.084 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="6.858 4.157 0.250" size="0.700 0.225 0.250" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="6.858 4.157 0.250" size="0.700 0.225 0.250" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="8.343 0.400 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.343 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="8.343 0.400 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.343 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="5.977 2.527 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.977 2.527 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="cylinder" pos="13.270 0.300 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.270 0.300 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.270 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.270 0.300 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="15.871 0.400 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.871 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="15.871 0.400 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.871 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="11.049 2.855 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="11.099 2.855 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="10.699 2.855 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="11.099 2.485 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="11.099 3.225 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="19.937 4.132 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="19.937 4.132 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="19.937 3.872 0.300" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="19.937 3.872 0.600" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="19.937 3.872 0.900" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="21.185 2.213 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.185 2.213 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="21.185 2.213 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.185 2.213 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="16.970 0.372 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.970 0.372 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.970 0.372 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.970 0.372 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="4.916 5.758 0.950" size="0.200 0.600 0.950" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="4.916 5.758 0.950" size="0.200 0.600 0.950" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="4.706 5.758 0.380" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.706 5.758 0.760" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.706 5.758 1.140" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.706 5.758 1.520" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="0.300 6.805 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="0.300 6.805 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.805 0.380" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.805 0.760" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.805 1.140" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.805 1.520" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="cylinder" pos="1.818 4.757 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.818 4.757 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="5.566 5.561 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.566 5.561 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="5.826 5.561 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.826 5.561 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.826 5.561 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="10.105 6.985 0.300" size="0.750 1.000 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="10.055 6.985 0.220" size="0.700 1.000 0.220" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="10.815 6.985 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="10.555 6.985 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="14.137 8.209 0.450" size="0.350 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.137 8.209 0.450" size="0.350 0.450" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.137 8.209 0.150" size="0.360 0.025" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.137 8.209 0.750" size="0.360 0.025" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="11.355 5.033 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.355 5.033 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="11.355 5.033 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.355 5.033 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="20.546 8.384 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.546 8.384 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="21.177 10.334 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.177 10.334 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="0.400 13.617 1.000" size="0.300 0.700 1.000" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="0.400 13.617 1.000" size="0.300 0.700 1.000" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="4.285 13.606 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.285 13.606 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="4.260 12.002 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.260 12.002 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.260 12.002 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.260 12.002 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="cylinder" pos="5.021 10.884 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.021 10.884 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="4.910 13.834 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="4.910 13.834 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="5.170 13.834 0.500" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="9.879 14.142 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.879 14.142 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.879 14.142 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.879 14.142 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="10.579 12.261 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.579 12.261 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.579 12.261 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.579 12.261 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="12.308 15.416 0.375" size="0.600 0.300 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="12.308 15.416 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="11.728 15.416 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="12.888 15.416 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="10.554 10.999 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.554 10.999 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="10.554 13.492 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.554 13.492 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="16.521 15.114 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="16.521 15.114 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="16.781 15.114 0.500" size="0.012 0.475 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="cylinder" pos="21.135 12.960 0.450" size="0.350 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.135 12.960 0.450" size="0.350 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.135 12.960 0.150" size="0.360 0.025" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.135 12.960 0.750" size="0.360 0.025" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="box" pos="20.881 15.466 0.500" size="0.500 0.250 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="20.881 15.466 0.500" size="0.500 0.250 0.500" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="20.881 15.206 0.500" size="0.475 0.012 0.015" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="box" pos="3.271 19.654 0.250" size="0.700 0.225 0.250" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="3.271 19.654 0.250" size="0.700 0.225 0.250" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="cylinder" pos="1.620 19.704 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.620 19.704 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="9.217 19.629 0.500" size="0.500 0.250 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="9.217 19.629 0.500" size="0.500 0.250 0.500" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="9.217 19.369 0.500" size="0.475 0.012 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="cylinder" pos="5.607 18.173 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.607 18.173 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.607 18.173 0.150" size="0.360 0.025" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.607 18.173 0.750" size="0.360 0.025" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="6.968 19.629 0.500" size="0.500 0.250 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="6.968 19.629 0.500" size="0.500 0.250 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="6.968 19.369 0.500" size="0.475 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="box" pos="14.696 19.654 0.250" size="0.700 0.225 0.250" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="14.696 19.654 0.250" size="0.700 0.225 0.250" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="cylinder" pos="12.144 16.091 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.144 16.091 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="18.554 19.679 0.950" size="0.600 0.200 0.950" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="18.554 19.679 0.950" size="0.600 0.200 0.950" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="18.554 19.469 0.380" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.554 19.469 0.760" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.554 19.469 1.140" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.554 19.469 1.520" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="box" pos="21.285 16.923 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="21.285 16.923 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="21.075 16.923 0.380" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="21.075 16.923 0.760" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="21.075 16.923 1.140" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="21.075 16.923 1.520" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
