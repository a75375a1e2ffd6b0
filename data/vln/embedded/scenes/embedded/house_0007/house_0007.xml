<mujoco model="house_0007">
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
    <light name="sun" pos="9.136 8.104 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="9.136 8.104 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="9.136 8.104 2.520" size="9.236 8.204 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="9.136 0.000 1.250" size="9.186 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="9.136 16.208 1.250" size="9.186 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 8.104 1.250" size="0.050 8.154 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="18.273 8.104 1.250" size="0.050 8.154 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.874 4.613 1.250" size="0.924 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="5.758 4.613 1.250" size="3.060 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="12.082 4.613 1.250" size="2.363 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="16.834 4.613 1.250" size="1.489 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="2.189 6.749 1.250" size="2.239 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="7.014 6.749 1.250" size="1.686 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="11.776 6.749 1.250" size="2.176 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="16.587 6.749 1.250" size="1.736 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.879 12.112 1.250" size="1.929 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="6.097 12.112 1.250" size="1.388 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="11.053 12.112 1.250" size="2.668 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="16.472 12.112 1.250" size="1.851 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="5.934 1.513 1.250" size="0.050 1.563 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="5.934 4.319 1.250" size="0.050 0.344 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="12.439 1.001 1.250" size="0.050 1.051 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_1" type="box" pos="12.439 3.808 1.250" size="0.050 0.855 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="6.492 8.612 1.250" size="0.050 1.913 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_1" type="box" pos="6.492 11.793 1.250" size="0.050 0.369 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="12.142 9.430 1.250" size="0.050 2.732 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.609 14.160 1.250" size="0.050 2.098 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="12.551 14.160 1.250" size="0.050 2.098 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.718 4.613 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.778 4.613 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.248 4.613 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.739 4.613 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.799 4.613 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.269 4.613 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.366 4.613 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.426 4.613 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.896 4.613 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.347 6.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.407 6.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.877 6.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.620 6.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.680 6.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.150 6.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.872 6.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.932 6.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.402 6.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.729 12.112 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.789 12.112 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.259 12.112 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.405 12.112 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.465 12.112 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.935 12.112 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.641 12.112 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.701 12.112 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.171 12.112 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.934 2.996 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.934 4.056 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.934 3.526 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.439 1.973 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.439 3.033 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.439 2.503 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.492 10.444 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.492 11.504 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.492 10.974 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.967 2.307 0.001" size="2.967 2.307 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.967 2.307 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.967 0.053 1.250" size="2.917 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.864 4.560 1.250" size="0.814 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.351 4.560 1.250" size="1.533 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.307 1.250" size="0.003 2.257 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.881 1.503 1.250" size="0.003 1.453 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.881 4.329 1.250" size="0.003 0.234 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="9.187 2.307 0.001" size="3.253 2.307 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.187 2.307 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.187 0.053 1.250" size="3.203 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.341 4.560 1.250" size="1.357 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.114 4.560 1.250" size="1.275 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.987 1.503 1.250" size="0.003 1.453 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.987 4.329 1.250" size="0.003 0.234 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.386 0.991 1.250" size="0.003 0.941 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.386 3.818 1.250" size="0.003 0.745 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.004 1.503 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.004 1.503 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="15.356 2.307 0.001" size="2.917 2.307 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.356 2.307 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.356 0.053 1.250" size="2.867 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.407 4.560 1.250" size="0.918 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.844 4.560 1.250" size="1.379 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.492 0.991 1.250" size="0.003 0.941 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.492 3.818 1.250" size="0.003 0.745 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.220 2.307 1.250" size="0.003 2.257 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="9.136 5.681 0.001" size="9.136 1.068 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.136 5.681 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.864 4.666 1.250" size="0.814 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.758 4.666 1.250" size="2.940 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.082 4.666 1.250" size="2.243 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.844 4.666 1.250" size="1.379 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="2.179 6.696 1.250" size="2.129 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.014 6.696 1.250" size="1.566 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.776 6.696 1.250" size="2.056 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.597 6.696 1.250" size="1.626 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 5.681 1.250" size="0.003 1.018 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="18.220 5.681 1.250" size="0.003 1.018 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="3.246 9.430 0.001" size="3.246 2.682 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="3.246 9.430 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.179 6.802 1.250" size="2.129 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.945 6.802 1.250" size="0.497 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="1.869 12.059 1.250" size="1.819 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.635 12.059 1.250" size="0.807 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.430 1.250" size="0.003 2.632 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.439 8.602 1.250" size="0.003 1.803 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.439 11.803 1.250" size="0.003 0.259 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 9.430 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 9.430 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="9.317 9.430 0.001" size="2.825 2.682 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.317 9.430 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.561 6.802 1.250" size="1.019 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.906 6.802 1.250" size="1.186 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="6.953 12.059 1.250" size="0.412 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.299 12.059 1.250" size="1.794 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="6.545 8.602 1.250" size="0.003 1.803 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="6.545 11.803 1.250" size="0.003 0.259 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.089 9.430 1.250" size="0.003 2.632 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="15.208 9.430 0.001" size="3.065 2.682 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.208 9.430 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.012 6.802 1.250" size="0.820 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.597 6.802 1.250" size="1.626 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="12.897 12.059 1.250" size="0.704 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.482 12.059 1.250" size="1.741 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="12.195 9.430 1.250" size="0.003 2.632 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.220 9.430 1.250" size="0.003 2.632 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="2.804 14.160 0.001" size="2.804 2.048 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.804 14.160 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.869 12.165 1.250" size="1.819 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.194 12.165 1.250" size="0.365 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="2.804 16.155 1.250" size="2.754 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 14.160 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.556 14.160 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="2.804 16.138 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.804 16.138 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="1.869 12.182 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.869 12.182 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="9.080 14.160 0.001" size="3.471 2.048 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.080 14.160 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.512 12.165 1.250" size="0.853 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.503 12.165 1.250" size="1.998 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.080 16.155 1.250" size="3.421 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.662 14.160 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="12.498 14.160 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.679 14.160 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.679 14.160 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="6.512 12.182 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.512 12.182 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="15.412 14.160 0.001" size="2.861 2.048 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.412 14.160 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.101 12.165 1.250" size="0.500 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.482 12.165 1.250" size="1.741 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.412 16.155 1.250" size="2.811 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.604 14.160 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.220 14.160 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.203 14.160 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.203 14.160 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="lm_025">
      <geom class="col" group="3" name="lm_025" type="box" pos="0.350 3.674 0.500" size="0.250 0.500 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 3.674 0.500" size="0.250 0.500 0.500" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 3.674 0.500" size="0.012 0.475 0.015" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_026">
      <geom class="col" group="3" name="lm_026" type="box" pos="5.484 1.799 0.900" size="0.350 0.400 0.900" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="5.484 1.799 0.900" size="0.350 0.400 0.900" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="5.124 1.799 0.900" size="0.012 0.380 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_027">
      <geom class="col" group="3" name="lm_027" type="box" pos="3.931 0.325 0.250" size="0.700 0.225 0.250" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="3.931 0.325 0.250" size="0.700 0.225 0.250" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_028">
      <geom class="col" group="3" name="lm_028" type="box" pos="6.284 1.723 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="6.284 1.723 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="6.544 1.723 0.500" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_029">
      <geom class="col" group="3" name="lm_029" type="box" pos="10.757 0.400 0.600" size="0.750 0.300 0.600" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="10.757 0.400 0.600" size="0.750 0.300 0.600" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_030">
      <geom class="col" group="3" name="lm_030" type="cylinder" pos="12.139 4.198 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.139 4.198 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.139 4.198 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.139 4.198 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_031">
      <geom class="col" group="3" name="lm_031" type="box" pos="17.370 0.400 0.375" size="0.600 0.300 0.375" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="17.370 0.400 0.725" size="0.600 0.300 0.025" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="17.950 0.400 0.350" size="0.020 0.270 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="16.790 0.400 0.350" size="0.020 0.270 0.350" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_032">
      <geom class="col" group="3" name="lm_032" type="box" pos="14.075 0.350 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="14.075 0.350 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="14.075 0.610 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_033">
      <geom class="col" group="3" name="lm_033" type="box" pos="17.973 2.510 0.950" size="0.200 0.600 0.950" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="17.973 2.510 0.950" size="0.200 0.600 0.950" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="17.763 2.510 0.380" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="17.763 2.510 0.760" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="17.763 2.510 1.140" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="17.763 2.510 1.520" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_034">
      <geom class="col" group="3" name="lm_034" type="box" pos="17.106 4.213 0.375" size="0.600 0.300 0.375" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="17.106 4.213 0.725" size="0.600 0.300 0.025" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="16.526 4.213 0.350" size="0.020 0.270 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="17.686 4.213 0.350" size="0.020 0.270 0.350" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_035">
      <geom class="col" group="3" name="lm_035" type="cylinder" pos="0.275 6.283 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 6.283 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="cylinder" pos="17.998 5.014 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.998 5.014 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="cylinder" pos="1.536 7.024 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.536 7.024 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="box" pos="3.313 7.174 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.313 7.174 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="cylinder" pos="6.092 8.293 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.092 8.293 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.092 8.293 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.092 8.293 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="box" pos="11.592 8.770 0.450" size="0.450 0.450 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="11.542 8.770 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="11.942 8.770 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="11.542 9.140 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="11.542 8.400 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="cylinder" pos="7.582 7.049 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.582 7.049 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.582 7.049 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.582 7.049 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="10.794 11.762 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="10.794 11.762 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="10.794 11.502 0.500" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="12.542 10.204 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.542 10.204 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="12.542 10.204 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.542 10.204 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="cylinder" pos="12.542 7.577 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.542 7.577 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="12.542 7.577 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.542 7.577 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="box" pos="17.948 9.080 0.250" size="0.225 0.700 0.250" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="17.948 9.080 0.250" size="0.225 0.700 0.250" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="5.259 14.926 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.259 14.926 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="4.999 14.926 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="4.999 14.926 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="4.999 14.926 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="0.850 14.519 0.300" size="0.750 1.000 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="0.900 14.519 0.220" size="0.700 1.000 0.220" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="0.140 14.519 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="0.400 14.519 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="4.067 15.908 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.067 15.908 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.067 15.908 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.067 15.908 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="11.087 15.883 0.300" size="0.250 0.225 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="11.087 15.883 0.300" size="0.250 0.225 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="12.201 13.969 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="12.201 13.969 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="11.941 13.969 0.300" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="11.941 13.969 0.600" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="11.941 13.969 0.900" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="10.094 12.512 1.000" size="0.700 0.300 1.000" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="10.094 12.512 1.000" size="0.700 0.300 1.000" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="12.826 15.286 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.826 15.286 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="17.773 14.683 0.300" size="0.400 0.850 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="17.773 14.683 0.300" size="0.400 0.850 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
