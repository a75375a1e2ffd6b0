<mujoco model="house_1016">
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
    <light name="sun" pos="9.189 7.986 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="9.189 7.986 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="9.189 7.986 2.520" size="9.289 8.086 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="9.189 0.000 1.250" size="9.239 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="9.189 15.973 1.250" size="9.239 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.986 1.250" size="0.050 8.036 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="18.378 7.986 1.250" size="0.050 8.036 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="1.004 5.238 1.250" size="1.054 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.734 5.238 1.250" size="1.776 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="9.444 5.238 1.250" size="2.035 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="14.054 5.238 1.250" size="1.674 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="17.528 5.238 1.250" size="0.900 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.304 7.091 1.250" size="0.354 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.704 7.091 1.250" size="3.147 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="10.015 7.091 1.250" size="1.264 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="13.909 7.091 1.250" size="1.729 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="17.483 7.091 1.250" size="0.945 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.577 12.154 1.250" size="1.627 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="5.345 12.154 1.250" size="1.241 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.413 12.154 1.250" size="1.927 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="14.254 12.154 1.250" size="2.014 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="17.798 12.154 1.250" size="0.630 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.878 2.619 1.250" size="0.050 2.669 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="9.848 2.619 1.250" size="0.050 2.669 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="14.156 2.619 1.250" size="0.050 2.669 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="4.906 9.623 1.250" size="0.050 2.581 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="9.937 7.468 1.250" size="0.050 0.427 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_1" type="box" pos="9.937 10.499 1.250" size="0.050 1.704 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="14.097 9.623 1.250" size="0.050 2.581 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.146 14.063 1.250" size="0.050 1.959 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="9.077 14.063 1.250" size="0.050 1.959 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="14.336 14.063 1.250" size="0.050 1.959 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.978 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.038 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.508 5.238 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.430 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.490 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.960 5.238 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.399 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.459 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.929 5.238 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.648 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.708 5.238 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.178 5.238 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.577 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.637 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.107 7.091 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.771 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.831 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.301 7.091 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.200 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.260 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.730 7.091 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.559 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.619 7.091 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.089 7.091 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.124 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.184 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.654 12.154 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.506 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.566 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.036 12.154 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.260 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.320 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.790 12.154 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.188 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.248 12.154 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.718 12.154 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.937 7.815 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.937 8.875 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.937 8.345 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.439 2.619 0.001" size="2.439 2.619 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.439 2.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.439 0.053 1.250" size="2.389 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.994 5.185 1.250" size="0.944 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.953 5.185 1.250" size="0.875 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.825 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="7.363 2.619 0.001" size="2.485 2.619 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.363 2.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.363 0.053 1.250" size="2.435 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.659 5.185 1.250" size="0.731 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.664 5.185 1.250" size="1.134 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.931 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.795 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.664 5.168 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.664 5.168 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="12.002 2.619 0.001" size="2.154 2.619 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.002 2.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.002 0.053 1.250" size="2.104 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.629 5.185 1.250" size="0.730 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.303 5.185 1.250" size="0.804 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.901 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.103 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="16.267 2.619 0.001" size="2.111 2.619 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.267 2.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.267 0.053 1.250" size="2.061 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.907 5.185 1.250" size="0.701 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.538 5.185 1.250" size="0.790 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.209 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.325 2.619 1.250" size="0.003 2.569 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="9.189 6.165 0.001" size="9.189 0.927 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.189 6.165 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.994 5.291 1.250" size="0.944 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.734 5.291 1.250" size="1.656 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="9.444 5.291 1.250" size="1.915 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="14.054 5.291 1.250" size="1.554 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.538 5.291 1.250" size="0.790 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.294 7.038 1.250" size="0.244 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.704 7.038 1.250" size="3.027 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.015 7.038 1.250" size="1.144 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.909 7.038 1.250" size="1.609 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.493 7.038 1.250" size="0.835 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.165 1.250" size="0.003 0.877 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="18.325 6.165 1.250" size="0.003 0.877 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.994 5.308 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.994 5.308 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="4.704 7.021 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.704 7.021 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.453 9.623 0.001" size="2.453 2.531 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.453 9.623 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.294 7.144 1.250" size="0.244 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.267 7.144 1.250" size="1.590 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.567 12.101 1.250" size="1.517 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.540 12.101 1.250" size="0.316 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.623 1.250" size="0.003 2.481 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.853 9.623 1.250" size="0.003 2.481 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="7.422 9.623 0.001" size="2.515 2.531 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.422 9.623 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.344 7.144 1.250" size="1.388 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.379 7.144 1.250" size="0.508 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.711 12.101 1.250" size="0.755 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="8.747 12.101 1.250" size="1.140 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.959 9.623 1.250" size="0.003 2.481 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.884 7.458 1.250" size="0.003 0.317 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.884 10.509 1.250" size="0.003 1.594 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="8.747 12.084 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.747 12.084 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="12.017 9.623 0.001" size="2.080 2.531 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.017 9.623 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.573 7.144 1.250" size="0.586 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.173 7.144 1.250" size="0.874 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.603 12.101 1.250" size="0.616 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.203 12.101 1.250" size="0.843 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.990 7.458 1.250" size="0.003 0.317 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.990 10.509 1.250" size="0.003 1.594 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.044 9.623 1.250" size="0.003 2.481 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="16.237 9.623 0.001" size="2.141 2.531 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.237 9.623 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.833 7.144 1.250" size="0.686 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.493 7.144 1.250" size="0.835 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.148 12.101 1.250" size="1.001 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.808 12.101 1.250" size="0.520 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.150 9.623 1.250" size="0.003 2.481 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.325 9.623 1.250" size="0.003 2.481 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.493 7.161 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.493 7.161 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="2.573 14.063 0.001" size="2.573 1.909 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.573 14.063 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.567 12.207 1.250" size="1.517 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.660 12.207 1.250" size="0.436 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="2.573 15.920 1.250" size="2.523 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.093 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.076 14.063 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.076 14.063 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
      <geom class="vis" group="1" type="box" pos="1.567 12.224 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.567 12.224 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="7.111 14.063 0.001" size="1.965 1.909 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.111 14.063 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.831 12.207 1.250" size="0.635 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.316 12.207 1.250" size="0.710 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.111 15.920 1.250" size="1.915 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.199 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.024 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.007 14.063 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.007 14.063 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="5.216 14.063 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.216 14.063 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="11.706 14.063 0.001" size="2.630 1.909 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.706 14.063 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.173 12.207 1.250" size="1.047 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="13.323 12.207 1.250" size="0.963 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.706 15.920 1.250" size="2.580 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.130 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.283 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="16.357 14.063 0.001" size="2.021 1.909 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.357 14.063 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.267 12.207 1.250" size="0.881 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="17.808 12.207 1.250" size="0.520 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.357 15.920 1.250" size="1.971 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.389 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.325 14.063 1.250" size="0.003 1.859 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.308 14.063 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.308 14.063 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="lm_029">
      <geom class="col" group="3" name="lm_029" type="box" pos="4.478 1.034 0.600" size="0.300 0.750 0.600" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="4.478 1.034 0.600" size="0.300 0.750 0.600" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_030">
      <geom class="col" group="3" name="lm_030" type="box" pos="4.578 3.615 0.950" size="0.200 0.600 0.950" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="4.578 3.615 0.950" size="0.200 0.600 0.950" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="4.368 3.615 0.380" size="0.012 0.570 0.015" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="4.368 3.615 0.760" size="0.012 0.570 0.015" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="4.368 3.615 1.140" size="0.012 0.570 0.015" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="4.368 3.615 1.520" size="0.012 0.570 0.015" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_031">
      <geom class="col" group="3" name="lm_031" type="box" pos="0.300 1.658 0.950" size="0.200 0.600 0.950" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="0.300 1.658 0.950" size="0.200 0.600 0.950" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 1.658 0.380" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 1.658 0.760" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 1.658 1.140" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 1.658 1.520" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_032">
      <geom class="col" group="3" name="lm_032" type="box" pos="5.178 4.367 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.178 4.367 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="5.388 4.367 0.380" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.388 4.367 0.760" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.388 4.367 1.140" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.388 4.367 1.520" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_033">
      <geom class="col" group="3" name="lm_033" type="box" pos="9.298 1.552 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="9.248 1.552 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="9.648 1.552 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="9.248 1.922 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="9.248 1.182 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_034">
      <geom class="col" group="3" name="lm_034" type="box" pos="6.833 0.400 0.375" size="0.600 0.300 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="6.833 0.400 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="7.413 0.400 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="6.253 0.400 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_035">
      <geom class="col" group="3" name="lm_035" type="cylinder" pos="11.293 0.400 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.293 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="11.293 0.400 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.293 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="cylinder" pos="13.856 4.775 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.856 4.775 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.856 4.775 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.856 4.775 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="box" pos="13.631 2.087 0.400" size="0.425 0.950 0.400" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="13.581 2.087 0.210" size="0.375 0.950 0.210" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="13.956 2.087 0.400" size="0.100 0.950 0.400" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="13.581 2.957 0.300" size="0.375 0.080 0.300" rgba="0.784 0.400 0.040 1"/>
      <geom class="vis" group="1" type="box" pos="13.581 1.217 0.300" size="0.375 0.080 0.300" rgba="0.784 0.400 0.040 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="cylinder" pos="17.978 2.728 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.978 2.728 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.978 2.728 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.978 2.728 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="box" pos="14.656 1.244 0.250" size="0.400 0.900 0.250" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="14.656 1.244 0.250" size="0.400 0.900 0.250" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="cylinder" pos="16.463 0.450 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.463 0.450 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.463 0.450 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.463 0.450 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="cylinder" pos="10.207 6.791 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.207 6.791 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.207 6.791 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.207 6.791 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="2.871 7.441 0.500" size="0.500 0.250 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="2.871 7.441 0.500" size="0.500 0.250 0.500" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="2.871 7.701 0.500" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="box" pos="0.919 11.654 0.375" size="0.650 0.400 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="0.919 11.654 0.725" size="0.650 0.400 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="0.329 11.994 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="0.329 11.314 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="1.509 11.994 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="1.509 11.314 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="5.406 10.546 0.375" size="0.400 0.650 0.375" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="5.406 10.546 0.725" size="0.400 0.650 0.025" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="5.066 9.956 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="5.746 9.956 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="5.066 11.136 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="5.746 11.136 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="9.487 10.554 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.487 10.554 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.487 10.554 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.487 10.554 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="5.406 8.390 0.375" size="0.400 0.650 0.375" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="5.406 8.390 0.725" size="0.400 0.650 0.025" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="5.066 7.800 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="5.746 7.800 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="5.066 8.980 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="5.746 8.980 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="cylinder" pos="13.822 8.792 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.822 8.792 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="18.078 9.390 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.078 9.390 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.078 9.390 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.078 9.390 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="14.497 8.129 0.375" size="0.300 0.600 0.375" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="14.497 8.129 0.725" size="0.300 0.600 0.025" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="14.497 7.549 0.350" size="0.270 0.020 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="14.497 8.709 0.350" size="0.270 0.020 0.350" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="14.922 11.604 0.450" size="0.450 0.450 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="14.922 11.554 0.210" size="0.450 0.400 0.210" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="14.922 11.954 0.450" size="0.450 0.100 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="14.552 11.554 0.300" size="0.080 0.400 0.300" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="15.292 11.554 0.300" size="0.080 0.400 0.300" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="2.139 15.423 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="2.139 15.373 0.210" size="0.450 0.400 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="2.139 15.773 0.450" size="0.450 0.100 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="1.769 15.373 0.300" size="0.080 0.400 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.509 15.373 0.300" size="0.080 0.400 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="4.436 15.673 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.436 15.673 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.436 15.673 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.436 15.673 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="8.527 14.094 0.450" size="0.450 0.450 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="8.477 14.094 0.210" size="0.400 0.450 0.210" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="8.877 14.094 0.450" size="0.100 0.450 0.450" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="8.477 14.464 0.300" size="0.400 0.080 0.300" rgba="0.400 0.120 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="8.477 13.724 0.300" size="0.400 0.080 0.300" rgba="0.400 0.120 0.520 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="5.646 14.999 0.375" size="0.400 0.650 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="5.646 14.999 0.725" size="0.400 0.650 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="5.306 14.409 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="5.986 14.409 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="5.306 15.589 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="5.986 15.589 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="9.683 15.423 0.450" size="0.450 0.450 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.683 15.373 0.210" size="0.450 0.400 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="9.683 15.773 0.450" size="0.450 0.100 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="9.313 15.373 0.300" size="0.080 0.400 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="10.053 15.373 0.300" size="0.080 0.400 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="cylinder" pos="9.477 13.836 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.477 13.836 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.477 13.836 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.477 13.836 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="14.761 14.358 0.450" size="0.325 0.350 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="14.761 14.358 0.450" size="0.325 0.350 0.450" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="17.303 15.648 0.250" size="0.700 0.225 0.250" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="17.303 15.648 0.250" size="0.700 0.225 0.250" rgba="0.120 0.620 0.200 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
