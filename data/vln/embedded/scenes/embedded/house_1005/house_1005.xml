<mujoco model="house_1005">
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
    <light name="sun" pos="10.522 10.831 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.522 10.831 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.522 10.831 2.520" size="10.622 10.931 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.522 0.000 1.250" size="10.572 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.522 21.661 1.250" size="10.572 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 10.831 1.250" size="0.050 10.881 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.044 10.831 1.250" size="0.050 10.881 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.812 4.770 1.250" size="0.862 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.814 4.770 1.250" size="2.239 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="9.930 4.770 1.250" size="1.977 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="15.591 4.770 1.250" size="2.783 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="20.184 4.770 1.250" size="0.910 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.238 9.791 1.250" size="1.288 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.950 9.791 1.250" size="1.524 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.869 9.791 1.250" size="2.495 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="15.411 9.791 1.250" size="2.147 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="19.776 9.791 1.250" size="1.318 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.542 11.851 1.250" size="1.592 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="6.521 11.851 1.250" size="2.486 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="10.845 11.851 1.250" size="0.938 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="14.495 11.851 1.250" size="1.813 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="19.151 11.851 1.250" size="1.943 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="1.317 17.083 1.250" size="1.367 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="5.851 17.083 1.250" size="2.267 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="11.206 17.083 1.250" size="2.188 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="16.315 17.083 1.250" size="2.021 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="20.165 17.083 1.250" size="0.929 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="5.992 2.385 1.250" size="0.050 2.435 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="10.301 2.385 1.250" size="0.050 2.435 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="15.019 0.988 1.250" size="0.050 1.038 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="15.019 3.873 1.250" size="0.050 0.947 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="4.987 7.280 1.250" size="0.050 2.561 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="10.350 7.280 1.250" size="0.050 2.561 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="15.429 7.280 1.250" size="0.050 2.561 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.511 14.467 1.250" size="0.050 2.666 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="10.892 14.467 1.250" size="0.050 2.666 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="15.640 14.467 1.250" size="0.050 2.666 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="5.265 18.346 1.250" size="0.050 1.313 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_1" type="box" pos="5.265 21.135 1.250" size="0.050 0.576 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="11.363 17.711 1.250" size="0.050 0.678 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="11.363 20.500 1.250" size="0.050 1.211 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="16.894 19.372 1.250" size="0.050 2.339 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="2.447 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.507 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.977 9.791 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.394 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.454 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.924 9.791 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.283 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.343 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.813 9.791 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.478 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.538 9.791 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.008 9.791 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.055 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.115 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.585 11.851 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.927 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.987 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.457 11.851 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.702 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.762 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.232 11.851 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.228 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.288 11.851 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.758 11.851 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.603 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.663 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.133 17.083 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.038 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.098 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.568 17.083 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.314 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.374 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.844 17.083 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.256 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.316 17.083 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.786 17.083 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.595 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.655 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.125 4.770 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.973 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.033 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.503 4.770 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.828 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.888 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.358 4.770 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.294 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.354 4.770 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.824 4.770 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.019 1.946 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.019 3.006 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.019 2.476 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.265 19.578 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.265 20.638 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.265 20.108 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.363 18.309 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.363 19.369 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.363 18.839 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.996 2.385 0.001" size="2.996 2.385 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.996 2.385 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.996 0.053 1.250" size="2.946 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.802 4.717 1.250" size="0.752 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.318 4.717 1.250" size="1.624 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.385 1.250" size="0.003 2.335 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.939 2.385 1.250" size="0.003 2.335 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.318 4.700 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.318 4.700 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="8.147 2.385 0.001" size="2.155 2.385 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.147 2.385 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.147 0.053 1.250" size="2.105 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.487 4.717 1.250" size="0.445 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.162 4.717 1.250" size="1.089 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.045 2.385 1.250" size="0.003 2.335 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.248 2.385 1.250" size="0.003 2.335 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.062 2.385 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.062 2.385 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="9.162 4.700 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.162 4.700 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="12.660 2.385 0.001" size="2.359 2.385 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.660 2.385 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.660 0.053 1.250" size="2.309 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.069 4.717 1.250" size="0.718 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.948 4.717 1.250" size="1.021 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.354 2.385 1.250" size="0.003 2.335 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.966 0.978 1.250" size="0.003 0.928 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.966 3.883 1.250" size="0.003 0.837 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="18.032 2.385 0.001" size="3.012 2.385 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.032 2.385 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="18.032 0.053 1.250" size="2.962 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.661 4.717 1.250" size="1.592 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.194 4.717 1.250" size="0.800 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.072 0.978 1.250" size="0.003 0.928 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.072 3.883 1.250" size="0.003 0.837 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.991 2.385 1.250" size="0.003 2.335 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="2.493 7.280 0.001" size="2.493 2.511 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.493 7.280 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.802 4.823 1.250" size="0.752 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.816 4.823 1.250" size="1.121 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="1.228 9.738 1.250" size="1.178 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.242 9.738 1.250" size="0.695 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.934 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.917 7.280 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.917 7.280 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="7.668 7.280 0.001" size="2.682 2.511 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.668 7.280 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.985 4.823 1.250" size="0.948 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.186 4.823 1.250" size="1.114 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.695 9.738 1.250" size="0.659 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.897 9.738 1.250" size="1.403 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.040 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="10.297 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="10.280 7.280 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.280 7.280 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="5.057 7.280 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.057 7.280 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="12.890 7.280 0.001" size="2.539 2.511 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.890 7.280 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.094 4.823 1.250" size="0.694 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="14.153 4.823 1.250" size="1.226 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.322 9.738 1.250" size="0.922 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="14.381 9.738 1.250" size="0.998 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.403 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.376 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="18.236 7.280 0.001" size="2.807 2.511 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.236 7.280 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.866 4.823 1.250" size="1.387 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.194 4.823 1.250" size="0.800 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.458 9.738 1.250" size="0.979 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.786 9.738 1.250" size="1.208 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="15.482 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.991 7.280 1.250" size="0.003 2.461 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="10.522 10.821 0.001" size="10.522 1.030 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.522 10.821 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.228 9.844 1.250" size="1.178 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.950 9.844 1.250" size="1.404 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.869 9.844 1.250" size="2.375 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.411 9.844 1.250" size="2.027 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.786 9.844 1.250" size="1.208 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.532 11.798 1.250" size="1.482 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="6.521 11.798 1.250" size="2.366 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.845 11.798 1.250" size="0.818 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.495 11.798 1.250" size="1.693 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.161 11.798 1.250" size="1.833 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.821 1.250" size="0.003 0.980 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.991 10.821 1.250" size="0.003 0.980 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="2.756 14.467 0.001" size="2.756 2.616 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.756 14.467 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.532 11.904 1.250" size="1.482 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.808 11.904 1.250" size="0.653 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="1.307 17.030 1.250" size="1.257 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.582 17.030 1.250" size="0.879 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.458 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.582 17.013 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.582 17.013 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="8.202 14.467 0.001" size="2.690 2.616 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.202 14.467 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.224 11.904 1.250" size="1.663 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.434 11.904 1.250" size="0.407 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="6.780 17.030 1.250" size="1.218 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.990 17.030 1.250" size="0.852 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.564 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.839 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.581 14.467 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.581 14.467 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="13.266 14.467 0.001" size="2.374 2.616 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.266 14.467 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.302 11.904 1.250" size="0.360 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.196 11.904 1.250" size="1.394 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.108 17.030 1.250" size="1.166 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.002 17.030 1.250" size="0.588 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="10.945 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.587 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="18.342 14.467 0.001" size="2.702 2.616 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.342 14.467 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.939 11.904 1.250" size="0.249 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="19.161 11.904 1.250" size="1.833 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.953 17.030 1.250" size="1.263 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="20.175 17.030 1.250" size="0.819 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.693 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="20.991 14.467 1.250" size="0.003 2.566 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.953 17.013 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.953 17.013 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="2.632 19.372 0.001" size="2.632 2.289 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.632 19.372 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.307 17.136 1.250" size="1.257 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.459 17.136 1.250" size="0.756 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="2.632 21.608 1.250" size="2.582 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 19.372 1.250" size="0.003 2.239 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.212 18.336 1.250" size="0.003 1.203 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.212 21.145 1.250" size="0.003 0.466 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.195 18.336 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.195 18.336 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
      <geom class="vis" group="1" type="box" pos="1.307 17.153 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.307 17.153 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="8.314 19.372 0.001" size="3.049 2.289 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.314 19.372 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.656 17.136 1.250" size="1.341 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.225 17.136 1.250" size="1.088 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.314 21.608 1.250" size="2.999 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.318 18.336 1.250" size="0.003 1.203 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.318 21.145 1.250" size="0.003 0.466 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.310 17.701 1.250" size="0.003 0.568 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.310 20.510 1.250" size="0.003 1.101 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.314 21.591 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.314 21.591 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="14.128 19.372 0.001" size="2.765 2.289 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.128 19.372 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.344 17.136 1.250" size="0.931 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.629 17.136 1.250" size="1.215 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.128 21.608 1.250" size="2.715 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.416 17.701 1.250" size="0.003 0.568 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.416 20.510 1.250" size="0.003 1.101 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.841 19.372 1.250" size="0.003 2.239 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.433 20.510 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.433 20.510 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="18.969 19.372 0.001" size="2.075 2.289 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.969 19.372 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.580 17.136 1.250" size="0.636 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="20.175 17.136 1.250" size="0.819 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="18.969 21.608 1.250" size="2.025 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.947 19.372 1.250" size="0.003 2.239 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="20.991 19.372 1.250" size="0.003 2.239 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="20.175 17.153 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.175 17.153 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="18.969 21.591 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.969 21.591 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="cylinder" pos="5.592 1.946 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.592 1.946 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.592 1.946 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.592 1.946 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="box" pos="2.424 0.475 0.500" size="0.650 0.375 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="2.424 0.475 0.500" size="0.650 0.375 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="box" pos="0.550 1.531 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.600 1.531 0.210" size="0.400 0.450 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.200 1.531 0.450" size="0.100 0.450 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 1.161 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 1.901 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="6.292 0.770 0.950" size="0.200 0.600 0.950" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="6.292 0.770 0.950" size="0.200 0.600 0.950" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="6.502 0.770 0.380" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="6.502 0.770 0.760" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="6.502 0.770 1.140" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="6.502 0.770 1.520" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="box" pos="9.801 2.079 0.375" size="0.400 0.650 0.375" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="9.801 2.079 0.725" size="0.400 0.650 0.025" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="10.141 2.669 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="9.461 2.669 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="10.141 1.489 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="9.461 1.489 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="9.371 4.420 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="9.371 4.420 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="9.371 4.160 0.500" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="10.601 0.623 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.601 0.623 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.601 0.623 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.601 0.623 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="12.337 0.475 0.500" size="0.650 0.375 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="12.337 0.475 0.500" size="0.650 0.375 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="20.374 0.350 0.500" size="0.500 0.250 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="20.374 0.350 0.500" size="0.500 0.250 0.500" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="20.374 0.610 0.500" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="16.358 0.400 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.358 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="16.358 0.400 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.358 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="18.738 0.275 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.738 0.275 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="4.662 6.175 0.250" size="0.225 0.700 0.250" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="4.662 6.175 0.250" size="0.225 0.700 0.250" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="0.350 5.693 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 5.693 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 5.693 0.500" size="0.012 0.475 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="4.662 8.701 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="4.662 8.701 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="cylinder" pos="1.367 9.391 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.367 9.391 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="1.367 9.391 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="1.367 9.391 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="5.312 8.496 0.300" size="0.225 0.250 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="5.312 8.496 0.300" size="0.225 0.250 0.300" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="9.950 8.532 0.375" size="0.300 0.600 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.950 8.532 0.725" size="0.300 0.600 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="9.950 9.112 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="9.950 7.952 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="9.800 5.717 0.450" size="0.450 0.450 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="9.750 5.717 0.210" size="0.400 0.450 0.210" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="10.150 5.717 0.450" size="0.100 0.450 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="9.750 6.087 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.750 5.347 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="5.537 6.365 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="5.587 6.365 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="5.187 6.365 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="5.587 5.995 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="5.587 6.735 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="10.900 7.407 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="10.950 7.407 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="10.550 7.407 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="10.950 7.037 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="10.950 7.777 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="15.029 6.234 1.000" size="0.300 0.700 1.000" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="15.029 6.234 1.000" size="0.300 0.700 1.000" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="15.129 8.078 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.129 8.078 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.129 8.078 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.129 8.078 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="10.900 9.102 0.450" size="0.450 0.450 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="10.950 9.102 0.210" size="0.400 0.450 0.210" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="10.550 9.102 0.450" size="0.100 0.450 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="10.950 8.732 0.300" size="0.400 0.080 0.300" rgba="0.784 0.400 0.040 1"/>
      <geom class="vis" group="1" type="box" pos="10.950 9.472 0.300" size="0.400 0.080 0.300" rgba="0.784 0.400 0.040 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="cylinder" pos="20.344 5.070 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.344 5.070 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.344 5.070 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.344 5.070 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="17.272 5.170 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.272 5.170 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.272 5.170 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.272 5.170 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="20.744 9.366 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.744 9.366 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.744 9.366 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.744 9.366 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="15.729 7.468 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="15.729 7.468 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="15.939 7.468 0.380" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="15.939 7.468 0.760" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="15.939 7.468 1.140" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="15.939 7.468 1.520" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="15.150 10.091 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.150 10.091 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.150 10.091 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.150 10.091 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="0.980 11.451 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.980 11.451 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.980 11.451 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.980 11.451 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="0.550 13.596 0.450" size="0.450 0.450 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.600 13.596 0.210" size="0.400 0.450 0.210" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.200 13.596 0.450" size="0.100 0.450 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 13.226 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 13.966 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="1.220 16.783 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="1.220 16.783 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="1.220 16.573 0.380" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="1.220 16.573 0.760" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="1.220 16.573 1.140" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="1.220 16.573 1.520" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="box" pos="5.161 13.243 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="5.161 13.243 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="4.901 13.243 0.500" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="box" pos="10.492 13.817 1.000" size="0.300 0.700 1.000" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="10.492 13.817 1.000" size="0.300 0.700 1.000" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="cylinder" pos="5.911 15.785 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.911 15.785 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.911 15.785 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.911 15.785 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="10.567 15.830 0.300" size="0.225 0.250 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="10.567 15.830 0.300" size="0.225 0.250 0.300" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="box" pos="11.292 14.168 0.375" size="0.300 0.600 0.375" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="11.292 14.168 0.725" size="0.300 0.600 0.025" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="11.292 13.588 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="11.292 14.748 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="box" pos="15.115 13.366 0.400" size="0.425 0.950 0.400" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="15.065 13.366 0.210" size="0.375 0.950 0.210" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="15.440 13.366 0.400" size="0.100 0.950 0.400" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="15.065 14.236 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="15.065 12.496 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="cylinder" pos="20.594 15.918 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.594 15.918 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.594 15.918 0.150" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.594 15.918 0.750" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="cylinder" pos="19.538 12.301 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.538 12.301 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.538 12.301 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.538 12.301 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="16.065 13.987 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="16.065 13.987 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="16.065 15.827 0.450" size="0.325 0.325 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.065 15.827 0.450" size="0.325 0.325 0.450" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="box" pos="0.500 20.589 0.300" size="0.400 0.850 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="0.500 20.589 0.300" size="0.400 0.850 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="box" pos="10.018 21.161 0.300" size="0.850 0.400 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="10.018 21.161 0.300" size="0.850 0.400 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="7.541 21.161 0.300" size="0.850 0.400 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="7.541 21.161 0.300" size="0.850 0.400 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="cylinder" pos="5.540 18.084 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.540 18.084 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="box" pos="16.394 18.514 0.300" size="0.400 0.850 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="16.394 18.514 0.300" size="0.400 0.850 0.300" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="cylinder" pos="12.430 21.386 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.430 21.386 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="box" pos="15.951 21.236 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="15.951 21.236 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="cylinder" pos="20.644 19.206 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.644 19.206 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="20.644 19.206 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.644 19.206 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="cylinder" pos="17.294 18.898 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.294 18.898 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.294 18.898 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.294 18.898 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
