<mujoco model="house_1015">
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
    <light name="sun" pos="10.537 7.721 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.537 7.721 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.537 7.721 2.520" size="10.637 7.821 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.537 0.000 1.250" size="10.587 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.537 15.443 1.250" size="10.587 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.721 1.250" size="0.050 7.771 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.074 7.721 1.250" size="0.050 7.771 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.892 4.297 1.250" size="0.942 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.068 4.297 1.250" size="1.334 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="7.706 4.297 1.250" size="1.404 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="13.008 4.297 1.250" size="2.998 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="17.616 4.297 1.250" size="0.710 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_5" type="box" pos="20.175 4.297 1.250" size="0.949 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.336 6.260 1.250" size="1.386 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.666 6.260 1.250" size="1.044 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="10.015 6.260 1.250" size="3.405 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="16.161 6.260 1.250" size="1.842 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="20.013 6.260 1.250" size="1.111 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.879 11.194 1.250" size="0.929 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.280 11.194 1.250" size="1.572 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.016 11.194 1.250" size="2.264 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="12.999 11.194 1.250" size="0.819 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="16.559 11.194 1.250" size="1.841 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="20.212 11.194 1.250" size="0.912 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="3.420 0.918 1.250" size="0.050 0.968 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="3.420 3.567 1.250" size="0.050 0.781 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="8.272 2.149 1.250" size="0.050 2.199 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="12.773 1.291 1.250" size="0.050 1.341 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="12.773 3.940 1.250" size="0.050 0.407 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="17.657 2.149 1.250" size="0.050 2.199 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="4.773 8.727 1.250" size="0.050 2.517 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="10.302 8.727 1.250" size="0.050 2.517 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="15.918 8.727 1.250" size="0.050 2.517 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.535 13.318 1.250" size="0.050 2.175 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="8.858 13.318 1.250" size="0.050 2.175 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="12.819 11.731 1.250" size="0.050 0.587 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_1" type="box" pos="12.819 14.355 1.250" size="0.050 1.138 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="16.664 11.947 1.250" size="0.050 0.803 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_1" type="box" pos="16.664 14.572 1.250" size="0.050 0.921 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.754 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.814 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.284 4.297 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.322 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.382 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.852 4.297 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.030 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.090 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.560 4.297 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.926 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.986 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.456 4.297 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.246 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.306 4.297 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.776 4.297 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.642 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.702 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.172 6.260 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.630 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.690 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.160 6.260 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.339 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.399 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.869 6.260 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.923 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.983 6.260 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.453 6.260 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.728 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.788 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.258 11.194 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.773 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.833 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.303 11.194 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.200 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.260 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.730 11.194 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.738 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.798 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.268 11.194 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.320 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.380 11.194 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.850 11.194 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.420 1.806 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.420 2.866 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.420 2.336 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.773 2.553 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.773 3.613 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.773 3.083 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.819 12.237 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.819 13.297 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.819 12.767 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.664 12.670 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.664 13.730 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.664 13.200 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="1.710 2.149 0.001" size="1.710 2.149 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.710 2.149 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.710 0.053 1.250" size="1.660 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.882 4.244 1.250" size="0.832 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.112 4.244 1.250" size="0.258 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.149 1.250" size="0.003 2.099 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.367 0.908 1.250" size="0.003 0.858 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.367 3.577 1.250" size="0.003 0.671 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.882 4.227 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.882 4.227 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
      <geom class="vis" group="1" type="box" pos="1.710 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.710 0.070 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="5.846 2.149 0.001" size="2.426 2.149 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.846 2.149 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.846 0.053 1.250" size="2.376 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.376 4.244 1.250" size="0.906 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.322 4.244 1.250" size="0.900 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.473 0.908 1.250" size="0.003 0.858 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.473 3.577 1.250" size="0.003 0.671 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.219 2.149 1.250" size="0.003 2.099 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="10.523 2.149 0.001" size="2.250 2.149 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.523 2.149 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.523 0.053 1.250" size="2.200 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.656 4.244 1.250" size="0.334 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.426 4.244 1.250" size="1.296 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.325 2.149 1.250" size="0.003 2.099 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.720 1.281 1.250" size="0.003 1.231 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.720 3.950 1.250" size="0.003 0.297 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="15.215 2.149 0.001" size="2.442 2.149 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.215 2.149 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.215 0.053 1.250" size="2.392 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.354 4.244 1.250" size="1.532 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.316 4.244 1.250" size="0.291 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.826 1.281 1.250" size="0.003 1.231 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.826 3.950 1.250" size="0.003 0.297 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.604 2.149 1.250" size="0.003 2.099 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.843 1.281 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.843 1.281 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="17.587 2.149 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.587 2.149 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="19.366 2.149 0.001" size="1.709 2.149 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.366 2.149 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.366 0.053 1.250" size="1.659 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="17.956 4.244 1.250" size="0.249 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.185 4.244 1.250" size="0.839 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="17.710 2.149 1.250" size="0.003 2.099 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.021 2.149 1.250" size="0.003 2.099 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.185 4.227 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.185 4.227 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="10.537 5.279 0.001" size="10.537 0.981 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.537 5.279 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.882 4.350 1.250" size="0.832 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="4.068 4.350 1.250" size="1.214 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="7.706 4.350 1.250" size="1.284 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="13.008 4.350 1.250" size="2.878 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.616 4.350 1.250" size="0.590 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.185 4.350 1.250" size="0.839 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="1.326 6.207 1.250" size="1.276 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="4.666 6.207 1.250" size="0.924 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="10.015 6.207 1.250" size="3.285 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.161 6.207 1.250" size="1.722 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.023 6.207 1.250" size="1.001 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 5.279 1.250" size="0.003 0.931 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.021 5.279 1.250" size="0.003 0.931 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="2.386 8.727 0.001" size="2.386 2.467 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.386 8.727 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.326 6.313 1.250" size="1.276 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.233 6.313 1.250" size="0.490 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.869 11.141 1.250" size="0.819 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.776 11.141 1.250" size="0.947 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.720 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.326 6.330 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.326 6.330 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="7.537 8.727 0.001" size="2.764 2.467 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.537 8.727 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.206 6.313 1.250" size="0.383 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.491 6.313 1.250" size="1.761 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="5.278 11.141 1.250" size="0.455 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.562 11.141 1.250" size="1.689 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.826 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="10.249 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.562 11.124 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.562 11.124 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="13.110 8.727 0.001" size="2.808 2.467 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.110 8.727 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.825 6.313 1.250" size="1.474 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.154 6.313 1.250" size="0.714 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.756 11.141 1.250" size="0.404 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.999 11.141 1.250" size="0.699 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.353 11.141 1.250" size="0.515 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.355 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.865 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="18.496 8.727 0.001" size="2.578 2.467 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.496 8.727 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.925 6.313 1.250" size="0.957 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="20.023 6.313 1.250" size="1.001 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.124 11.141 1.250" size="1.156 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="20.222 11.141 1.250" size="0.802 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="15.971 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.021 8.727 1.250" size="0.003 2.417 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.124 11.124 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.124 11.124 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.268 13.318 0.001" size="2.268 2.125 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.268 13.318 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.869 11.247 1.250" size="0.819 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="3.657 11.247 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="2.268 15.390 1.250" size="2.218 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.318 1.250" size="0.003 2.075 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.482 13.318 1.250" size="0.003 2.075 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.869 11.264 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.869 11.264 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="0.070 13.318 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 13.318 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="6.697 13.318 0.001" size="2.161 2.125 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.697 13.318 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.159 11.247 1.250" size="0.574 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.840 11.247 1.250" size="0.968 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.697 15.390 1.250" size="2.111 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.588 13.318 1.250" size="0.003 2.075 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.805 13.318 1.250" size="0.003 2.075 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.840 11.264 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.840 11.264 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="10.839 13.318 0.001" size="1.980 2.125 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.839 13.318 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.034 11.247 1.250" size="1.126 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="12.535 11.247 1.250" size="0.234 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.839 15.390 1.250" size="1.930 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.911 13.318 1.250" size="0.003 2.075 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="12.766 11.721 1.250" size="0.003 0.477 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="12.766 14.365 1.250" size="0.003 1.028 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.928 13.318 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.928 13.318 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="14.741 13.318 0.001" size="1.922 2.125 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.741 13.318 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.284 11.247 1.250" size="0.415 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="15.726 11.247 1.250" size="0.888 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.741 15.390 1.250" size="1.872 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.872 11.721 1.250" size="0.003 0.477 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.872 14.365 1.250" size="0.003 1.028 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.611 11.937 1.250" size="0.003 0.693 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.611 14.582 1.250" size="0.003 0.811 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.741 15.373 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.741 15.373 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="12.889 14.365 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.889 14.365 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="18.869 13.318 0.001" size="2.205 2.125 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.869 13.318 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.497 11.247 1.250" size="0.783 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="20.222 11.247 1.250" size="0.802 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="18.869 15.390 1.250" size="2.155 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="16.717 11.937 1.250" size="0.003 0.693 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="16.717 14.582 1.250" size="0.003 0.811 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="21.021 13.318 1.250" size="0.003 2.075 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="box" pos="0.350 2.097 0.500" size="0.250 0.500 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 2.097 0.500" size="0.250 0.500 0.500" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 2.097 0.500" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="cylinder" pos="0.561 3.847 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.561 3.847 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.561 3.847 0.150" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.561 3.847 0.750" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="box" pos="4.427 0.300 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="4.427 0.300 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="4.427 0.510 0.380" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="4.427 0.510 0.760" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="4.427 0.510 1.140" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="4.427 0.510 1.520" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="box" pos="7.747 2.017 0.400" size="0.425 0.950 0.400" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="7.697 2.017 0.210" size="0.375 0.950 0.210" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="8.072 2.017 0.400" size="0.100 0.950 0.400" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="7.697 2.887 0.300" size="0.375 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
      <geom class="vis" group="1" type="box" pos="7.697 1.147 0.300" size="0.375 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="cylinder" pos="7.283 4.022 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.283 4.022 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="box" pos="10.715 0.500 0.375" size="0.650 0.400 0.375" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="10.715 0.500 0.725" size="0.650 0.400 0.025" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="11.305 0.160 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="11.305 0.840 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="10.125 0.160 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="10.125 0.840 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="cylinder" pos="9.095 0.300 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.095 0.300 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.095 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.095 0.300 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="8.572 1.956 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.572 1.956 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.572 1.956 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.572 1.956 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="15.159 0.325 0.300" size="0.800 0.225 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="15.159 0.325 0.300" size="0.800 0.225 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="13.223 0.987 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.223 0.987 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.223 0.987 0.150" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.223 0.987 0.750" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="17.332 1.516 0.300" size="0.225 0.800 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="17.332 1.516 0.300" size="0.225 0.800 0.300" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="19.855 0.325 0.250" size="0.700 0.225 0.250" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="19.855 0.325 0.250" size="0.700 0.225 0.250" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="18.157 1.981 0.375" size="0.400 0.650 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="18.157 1.981 0.725" size="0.400 0.650 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="17.817 1.391 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="18.497 1.391 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="17.817 2.571 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="18.497 2.571 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="20.799 5.191 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.799 5.191 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="0.400 5.797 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 5.797 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 5.797 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 5.797 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="0.350 9.999 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 9.999 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 9.999 0.500" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="4.373 8.468 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.373 8.468 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.373 8.468 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.373 8.468 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="5.123 9.408 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="5.123 9.408 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="5.383 9.408 0.500" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="9.902 7.039 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.902 7.039 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.902 7.039 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.902 7.039 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="9.877 9.764 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.877 9.764 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="11.152 8.696 0.300" size="0.750 1.000 0.300" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="11.202 8.696 0.220" size="0.700 1.000 0.220" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="10.442 8.696 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="10.702 8.696 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="15.568 7.747 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="15.568 7.747 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="15.308 7.747 0.300" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="15.308 7.747 0.600" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="15.308 7.747 0.900" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="10.934 6.660 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.934 6.660 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="10.934 6.660 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.934 6.660 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="16.318 7.965 0.375" size="0.300 0.600 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.318 7.965 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="16.318 7.385 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.318 8.545 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="20.674 9.496 1.000" size="0.300 0.700 1.000" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="20.674 9.496 1.000" size="0.300 0.700 1.000" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="16.468 9.887 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="16.518 9.887 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="16.118 9.887 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="16.518 9.517 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="16.518 10.257 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="2.876 15.118 0.250" size="0.700 0.225 0.250" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="2.876 15.118 0.250" size="0.700 0.225 0.250" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="0.275 11.923 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 11.923 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="0.750 15.093 0.500" size="0.500 0.250 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="0.750 15.093 0.500" size="0.500 0.250 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.750 14.833 0.500" size="0.475 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="8.533 14.272 0.250" size="0.225 0.700 0.250" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="8.533 14.272 0.250" size="0.225 0.700 0.250" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="6.124 15.043 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.124 15.043 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.124 15.043 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.124 15.043 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="9.600 11.594 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.600 11.594 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.600 11.594 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.600 11.594 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="10.066 15.043 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.066 15.043 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="10.066 15.043 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.066 15.043 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="15.675 15.093 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="15.675 15.093 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="15.675 14.833 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="box" pos="18.268 15.018 0.450" size="0.325 0.325 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="18.268 15.018 0.450" size="0.325 0.325 0.450" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="20.674 14.372 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.674 14.372 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="20.674 14.372 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.674 14.372 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
