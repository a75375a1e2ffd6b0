<mujoco model="house_0009">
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
    <light name="sun" pos="10.658 7.563 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.658 7.563 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.658 7.563 2.520" size="10.758 7.663 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.658 0.000 1.250" size="10.708 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.658 15.126 1.250" size="10.708 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.563 1.250" size="0.050 7.613 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.315 7.563 1.250" size="0.050 7.613 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="1.222 4.081 1.250" size="1.272 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="6.648 4.081 1.250" size="3.254 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="12.960 4.081 1.250" size="2.158 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="17.693 4.081 1.250" size="1.675 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="20.817 4.081 1.250" size="0.548 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.438 5.996 1.250" size="1.488 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="5.681 5.996 1.250" size="1.856 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.678 5.996 1.250" size="1.241 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="13.140 5.996 1.250" size="1.321 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="17.006 5.996 1.250" size="1.645 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="20.458 5.996 1.250" size="0.907 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.887 10.744 1.250" size="0.937 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="5.089 10.744 1.250" size="2.366 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.905 10.744 1.250" size="1.549 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="15.541 10.744 1.250" size="3.187 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="20.497 10.744 1.250" size="0.868 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="5.994 0.410 1.250" size="0.050 0.460 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="5.994 2.951 1.250" size="0.050 1.180 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="11.540 2.041 1.250" size="0.050 2.091 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="16.833 0.667 1.250" size="0.050 0.717 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="16.833 3.208 1.250" size="0.050 0.923 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="5.230 8.370 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="9.459 8.370 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="13.148 8.370 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_4_0" type="box" pos="17.132 8.370 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.317 12.935 1.250" size="0.050 2.241 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="9.668 12.935 1.250" size="0.050 2.241 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="15.205 12.935 1.250" size="0.050 2.241 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="2.414 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.474 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.944 4.081 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.822 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.882 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.352 4.081 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.038 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.098 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.568 4.081 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.288 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.348 4.081 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.818 4.081 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.846 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.906 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.376 5.996 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.457 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.517 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.987 5.996 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.839 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.899 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.369 5.996 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.381 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.441 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.911 5.996 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.571 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.631 5.996 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.101 5.996 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.744 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.804 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.274 10.744 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.375 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.435 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.905 10.744 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.374 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.434 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.904 10.744 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.649 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.709 10.744 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.179 10.744 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.994 0.791 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.994 1.851 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.994 1.321 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.833 1.305 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.833 2.365 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.833 1.835 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.997 2.041 0.001" size="2.997 2.041 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.997 2.041 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.997 0.053 1.250" size="2.947 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.212 4.028 1.250" size="1.162 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.729 4.028 1.250" size="1.215 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.041 1.250" size="0.003 1.991 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.941 0.400 1.250" size="0.003 0.350 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.941 2.961 1.250" size="0.003 1.070 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="2.997 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.997 0.070 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="8.767 2.041 0.001" size="2.773 2.041 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.767 2.041 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.767 0.053 1.250" size="2.723 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="7.913 4.028 1.250" size="1.869 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.206 4.028 1.250" size="0.284 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.047 0.400 1.250" size="0.003 0.350 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.047 2.961 1.250" size="0.003 1.070 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.487 2.041 1.250" size="0.003 1.991 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="14.187 2.041 0.001" size="2.646 2.041 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.187 2.041 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.187 0.053 1.250" size="2.596 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="13.294 4.028 1.250" size="1.704 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.460 4.028 1.250" size="0.322 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.593 2.041 1.250" size="0.003 1.991 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.780 0.657 1.250" size="0.003 0.607 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.780 3.218 1.250" size="0.003 0.813 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.610 2.041 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.610 2.041 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="14.187 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.187 0.070 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="19.074 2.041 0.001" size="2.241 2.041 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.074 2.041 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.074 0.053 1.250" size="2.191 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.066 4.028 1.250" size="1.183 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="20.827 4.028 1.250" size="0.438 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.886 0.657 1.250" size="0.003 0.607 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.886 3.218 1.250" size="0.003 0.813 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.262 2.041 1.250" size="0.003 1.991 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.066 4.011 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.066 4.011 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="16.903 3.218 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.903 3.218 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="10.658 5.039 0.001" size="10.658 0.957 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.658 5.039 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.212 4.134 1.250" size="1.162 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="6.648 4.134 1.250" size="3.134 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.960 4.134 1.250" size="2.038 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.693 4.134 1.250" size="1.555 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="20.827 4.134 1.250" size="0.438 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="1.428 5.943 1.250" size="1.378 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="5.681 5.943 1.250" size="1.736 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="9.678 5.943 1.250" size="1.121 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.140 5.943 1.250" size="1.201 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.006 5.943 1.250" size="1.525 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="20.468 5.943 1.250" size="0.797 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 5.039 1.250" size="0.003 0.907 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="21.262 5.039 1.250" size="0.003 0.907 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 5.039 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 5.039 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.615 8.370 0.001" size="2.615 2.374 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.615 8.370 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.428 6.049 1.250" size="1.378 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.563 6.049 1.250" size="0.617 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.877 10.691 1.250" size="0.827 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.012 10.691 1.250" size="1.168 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.177 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 8.370 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 8.370 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="7.345 8.370 0.001" size="2.115 2.374 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.345 8.370 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.348 6.049 1.250" size="1.069 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.983 6.049 1.250" size="0.426 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.307 10.691 1.250" size="1.028 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.942 10.691 1.250" size="0.467 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.283 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.406 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.348 6.066 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.348 6.066 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="6.307 10.674 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.307 10.674 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="11.304 8.370 0.001" size="1.844 2.374 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.304 8.370 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.154 6.049 1.250" size="0.645 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.518 6.049 1.250" size="0.580 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.422 10.691 1.250" size="0.912 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.786 10.691 1.250" size="0.312 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.512 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.095 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.529 8.370 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.529 8.370 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="15.140 8.370 0.001" size="1.992 2.374 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.140 8.370 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.769 6.049 1.250" size="0.571 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.282 6.049 1.250" size="0.801 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="15.140 10.691 1.250" size="1.942 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="13.201 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.079 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.282 6.066 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.282 6.066 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="19.224 8.370 0.001" size="2.091 2.374 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.224 8.370 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.856 6.049 1.250" size="0.674 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.468 6.049 1.250" size="0.797 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="17.895 10.691 1.250" size="0.713 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.507 10.691 1.250" size="0.758 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="17.185 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="21.262 8.370 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.658 12.935 0.001" size="2.658 2.191 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.658 12.935 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.877 10.797 1.250" size="0.827 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.055 10.797 1.250" size="1.211 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="2.658 15.073 1.250" size="2.608 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.264 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="7.492 12.935 0.001" size="2.175 2.191 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.492 12.935 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.351 10.797 1.250" size="0.984 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.046 10.797 1.250" size="0.571 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="7.492 15.073 1.250" size="2.125 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.370 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.615 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="12.436 12.935 0.001" size="2.768 2.191 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.436 12.935 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.526 10.797 1.250" size="0.808 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.814 10.797 1.250" size="1.340 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.436 15.073 1.250" size="2.718 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.721 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.152 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.526 10.814 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.526 10.814 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="18.260 12.935 0.001" size="3.055 2.191 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.260 12.935 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.932 10.797 1.250" size="1.677 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.507 10.797 1.250" size="0.758 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="18.260 15.073 1.250" size="3.005 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="15.258 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.262 12.935 1.250" size="0.003 2.141 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="18.260 15.056 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.260 15.056 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="15.275 12.935 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.275 12.935 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="lm_032">
      <geom class="col" group="3" name="lm_032" type="box" pos="0.550 3.142 0.450" size="0.450 0.450 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="0.600 3.142 0.210" size="0.400 0.450 0.210" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.200 3.142 0.450" size="0.100 0.450 0.450" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 2.772 0.300" size="0.400 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 3.512 0.300" size="0.400 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
    </body>
    <body name="lm_033">
      <geom class="col" group="3" name="lm_033" type="cylinder" pos="0.999 0.300 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.999 0.300 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.999 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.999 0.300 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_034">
      <geom class="col" group="3" name="lm_034" type="cylinder" pos="11.090 1.325 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.090 1.325 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.090 1.325 0.150" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.090 1.325 0.750" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_035">
      <geom class="col" group="3" name="lm_035" type="box" pos="7.561 3.731 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="7.561 3.731 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="7.561 3.471 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="cylinder" pos="9.241 0.450 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.241 0.450 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.241 0.450 0.150" size="0.360 0.025" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.241 0.450 0.750" size="0.360 0.025" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="box" pos="11.865 3.438 0.300" size="0.225 0.250 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="11.865 3.438 0.300" size="0.225 0.250 0.300" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="box" pos="12.090 1.723 0.450" size="0.450 0.450 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="12.140 1.723 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="11.740 1.723 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="12.140 1.353 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="12.140 2.093 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="box" pos="18.893 0.500 0.375" size="0.650 0.400 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="18.893 0.500 0.725" size="0.650 0.400 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="19.483 0.160 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="19.483 0.840 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.303 0.160 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.303 0.840 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="cylinder" pos="20.865 0.570 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.865 0.570 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.865 0.570 0.150" size="0.360 0.025" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.865 0.570 0.750" size="0.360 0.025" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="cylinder" pos="0.275 5.293 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 5.293 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="4.730 9.045 0.300" size="0.400 0.850 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="4.730 9.045 0.300" size="0.400 0.850 0.300" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="0.559 10.469 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.559 10.469 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="5.655 7.713 0.450" size="0.325 0.350 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="5.655 7.713 0.450" size="0.325 0.350 0.450" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="box" pos="5.655 9.875 0.450" size="0.325 0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="5.655 9.875 0.450" size="0.325 0.350 0.450" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="12.748 8.551 1.000" size="0.300 0.700 1.000" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="12.748 8.551 1.000" size="0.300 0.700 1.000" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="10.309 8.477 0.300" size="0.750 1.000 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="10.359 8.477 0.220" size="0.700 1.000 0.220" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="9.599 8.477 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="9.859 8.477 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="16.582 9.774 0.450" size="0.450 0.450 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="16.532 9.774 0.210" size="0.400 0.450 0.210" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="16.932 9.774 0.450" size="0.100 0.450 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="16.532 10.144 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="16.532 9.404 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="16.832 7.550 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.832 7.550 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="16.622 7.550 0.380" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.622 7.550 0.760" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.622 7.550 1.140" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.622 7.550 1.520" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="17.607 8.466 0.500" size="0.375 0.650 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="17.607 8.466 0.500" size="0.375 0.650 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="20.559 6.296 0.850" size="0.200 0.850" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.559 6.296 0.020" size="0.140 0.020" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.559 6.296 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.559 6.296 1.550" size="0.200 0.150" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="3.607 14.776 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="3.607 14.776 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="3.607 14.516 0.300" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="3.607 14.516 0.600" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="3.607 14.516 0.900" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="cylinder" pos="5.017 12.502 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.017 12.502 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.017 12.502 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.017 12.502 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="0.550 13.987 0.450" size="0.450 0.450 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="0.600 13.987 0.210" size="0.400 0.450 0.210" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.200 13.987 0.450" size="0.100 0.450 0.450" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 13.617 0.300" size="0.400 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 14.357 0.300" size="0.400 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="8.379 14.626 0.250" size="0.900 0.400 0.250" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="8.379 14.626 0.250" size="0.900 0.400 0.250" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="cylinder" pos="5.717 12.938 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.717 12.938 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.717 12.938 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.717 12.938 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="10.068 13.955 0.600" size="0.300 0.750 0.600" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="10.068 13.955 0.600" size="0.300 0.750 0.600" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="11.757 14.826 0.950" size="0.600 0.200 0.950" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="11.757 14.826 0.950" size="0.600 0.200 0.950" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="11.757 14.616 0.380" size="0.570 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="11.757 14.616 0.760" size="0.570 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="11.757 14.616 1.140" size="0.570 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="11.757 14.616 1.520" size="0.570 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="17.677 14.601 0.400" size="0.950 0.425 0.400" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="17.677 14.551 0.210" size="0.950 0.375 0.210" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="17.677 14.926 0.400" size="0.950 0.100 0.400" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="16.807 14.551 0.300" size="0.080 0.375 0.300" rgba="0.400 0.120 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.547 14.551 0.300" size="0.080 0.375 0.300" rgba="0.400 0.120 0.520 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="15.505 14.658 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.505 14.658 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.505 14.658 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.505 14.658 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="20.990 11.836 0.300" size="0.225 0.800 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="20.990 11.836 0.300" size="0.225 0.800 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="15.755 12.994 0.450" size="0.450 0.450 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="15.805 12.994 0.210" size="0.400 0.450 0.210" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="15.405 12.994 0.450" size="0.100 0.450 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="15.805 12.624 0.300" size="0.400 0.080 0.300" rgba="0.096 0.496 0.160 1"/>
      <geom class="vis" group="1" type="box" pos="15.805 13.364 0.300" size="0.400 0.080 0.300" rgba="0.096 0.496 0.160 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
