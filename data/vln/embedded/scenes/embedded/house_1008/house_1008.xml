<mujoco model="house_1008">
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
    <light name="sun" pos="9.120 8.370 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="9.120 8.370 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="9.120 8.370 2.520" size="9.220 8.470 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="9.120 0.000 1.250" size="9.170 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="9.120 16.740 1.250" size="9.170 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 8.370 1.250" size="0.050 8.420 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="18.241 8.370 1.250" size="0.050 8.420 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.355 5.164 1.250" size="0.405 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.566 5.164 1.250" size="2.906 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="11.649 5.164 1.250" size="3.278 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="17.059 5.164 1.250" size="1.232 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.015 7.123 1.250" size="1.065 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.265 7.123 1.250" size="1.285 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="8.941 7.123 1.250" size="2.491 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="14.087 7.123 1.250" size="1.756 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="17.517 7.123 1.250" size="0.774 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.477 12.422 1.250" size="0.527 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.301 12.422 1.250" size="2.396 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.227 12.422 1.250" size="1.630 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="13.753 12.422 1.250" size="1.995 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="17.470 12.422 1.250" size="0.821 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="5.551 2.582 1.250" size="0.050 2.632 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="12.507 2.582 1.250" size="0.050 2.632 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="3.713 9.772 1.250" size="0.050 2.700 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="8.222 9.772 1.250" size="0.050 2.700 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="13.504 9.772 1.250" size="0.050 2.700 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.954 13.201 1.250" size="0.050 0.829 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_1" type="box" pos="4.954 15.860 1.250" size="0.050 0.930 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="10.190 14.581 1.250" size="0.050 2.209 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="14.293 14.581 1.250" size="0.050 2.209 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="0.680 5.164 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.740 5.164 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.210 5.164 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.392 5.164 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.452 5.164 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.922 5.164 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.847 5.164 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.907 5.164 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.377 5.164 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.000 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.060 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.530 7.123 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.470 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.530 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.000 7.123 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.352 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.412 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.882 7.123 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.763 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.823 7.123 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.293 7.123 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.924 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.984 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.454 12.422 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.617 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.677 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.147 12.422 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.777 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.837 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.307 12.422 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.668 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.728 12.422 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.198 12.422 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.954 13.950 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.954 15.010 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.954 14.480 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.775 2.582 0.001" size="2.775 2.582 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.775 2.582 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.775 0.053 1.250" size="2.725 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.345 5.111 1.250" size="0.295 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="3.641 5.111 1.250" size="1.860 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.582 1.250" size="0.003 2.532 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.498 2.582 1.250" size="0.003 2.532 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="9.029 2.582 0.001" size="3.478 2.582 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.029 2.582 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.029 0.053 1.250" size="3.428 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="6.476 5.111 1.250" size="0.875 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="10.474 5.111 1.250" size="1.983 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="5.604 2.582 1.250" size="0.003 2.532 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="12.454 2.582 1.250" size="0.003 2.532 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="15.374 2.582 0.001" size="2.867 2.582 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.374 2.582 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.374 0.053 1.250" size="2.817 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.682 5.111 1.250" size="1.125 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.069 5.111 1.250" size="1.122 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.560 2.582 1.250" size="0.003 2.532 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="18.188 2.582 1.250" size="0.003 2.532 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="18.171 2.582 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.171 2.582 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="9.120 6.143 0.001" size="9.120 0.980 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.120 6.143 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.345 5.217 1.250" size="0.295 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.566 5.217 1.250" size="2.786 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.649 5.217 1.250" size="3.158 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="17.069 5.217 1.250" size="1.122 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="1.005 7.070 1.250" size="0.955 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.265 7.070 1.250" size="1.165 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.941 7.070 1.250" size="2.371 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.087 7.070 1.250" size="1.636 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="17.527 7.070 1.250" size="0.664 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.143 1.250" size="0.003 0.930 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="18.188 6.143 1.250" size="0.003 0.930 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="1.856 9.772 0.001" size="1.856 2.650 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.856 9.772 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.005 7.176 1.250" size="0.955 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.381 7.176 1.250" size="0.281 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.467 12.369 1.250" size="0.417 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="2.843 12.369 1.250" size="0.819 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.660 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="5.967 9.772 0.001" size="2.255 2.650 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.967 9.772 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.596 7.176 1.250" size="0.834 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="7.371 7.176 1.250" size="0.801 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.170 12.369 1.250" size="1.407 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="7.945 12.369 1.250" size="0.228 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.766 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.169 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="10.863 9.772 0.001" size="2.641 2.650 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.863 9.772 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.792 7.176 1.250" size="1.520 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.953 7.176 1.250" size="0.501 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.505 12.369 1.250" size="1.233 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.666 12.369 1.250" size="0.788 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.275 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.451 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="15.873 9.772 0.001" size="2.368 2.650 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.873 9.772 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.638 7.176 1.250" size="1.084 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.527 7.176 1.250" size="0.664 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.591 12.369 1.250" size="1.037 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.480 12.369 1.250" size="0.711 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.557 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.188 9.772 1.250" size="0.003 2.600 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.171 9.772 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.171 9.772 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="2.477 14.581 0.001" size="2.477 2.159 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.477 14.581 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.467 12.475 1.250" size="0.417 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="3.464 12.475 1.250" size="1.440 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="2.477 16.687 1.250" size="2.427 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 14.581 1.250" size="0.003 2.109 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.901 13.191 1.250" size="0.003 0.719 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.901 15.870 1.250" size="0.003 0.820 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.884 15.870 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.884 15.870 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="7.572 14.581 0.001" size="2.618 2.159 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.572 14.581 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.790 12.475 1.250" size="0.787 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.929 12.475 1.250" size="1.212 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.572 16.687 1.250" size="2.568 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.007 13.191 1.250" size="0.003 0.719 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.007 15.870 1.250" size="0.003 0.820 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.137 14.581 1.250" size="0.003 2.109 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="12.242 14.581 0.001" size="2.051 2.159 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.242 14.581 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.489 12.475 1.250" size="0.249 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.060 12.475 1.250" size="1.183 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.242 16.687 1.250" size="2.001 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="10.243 14.581 1.250" size="0.003 2.109 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.240 14.581 1.250" size="0.003 2.109 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.223 14.581 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.223 14.581 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="16.267 14.581 0.001" size="1.974 2.159 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.267 14.581 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.986 12.475 1.250" size="0.642 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.480 12.475 1.250" size="0.711 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="16.267 16.687 1.250" size="1.924 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="14.346 14.581 1.250" size="0.003 2.109 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.188 14.581 1.250" size="0.003 2.109 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="16.267 16.670 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.267 16.670 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="lm_027">
      <geom class="col" group="3" name="lm_027" type="box" pos="5.051 3.045 0.300" size="0.400 0.850 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="5.051 3.045 0.300" size="0.400 0.850 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_028">
      <geom class="col" group="3" name="lm_028" type="cylinder" pos="4.451 0.275 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.451 0.275 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_029">
      <geom class="col" group="3" name="lm_029" type="cylinder" pos="2.882 0.275 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="2.882 0.275 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_030">
      <geom class="col" group="3" name="lm_030" type="box" pos="0.500 2.650 0.300" size="0.400 0.850 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="0.500 2.650 0.300" size="0.400 0.850 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_031">
      <geom class="col" group="3" name="lm_031" type="box" pos="5.901 1.978 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="5.901 1.978 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="6.161 1.978 0.500" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_032">
      <geom class="col" group="3" name="lm_032" type="box" pos="12.082 3.046 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="12.082 3.046 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_033">
      <geom class="col" group="3" name="lm_033" type="box" pos="11.303 0.350 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="11.303 0.350 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="11.303 0.610 0.500" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_034">
      <geom class="col" group="3" name="lm_034" type="box" pos="14.712 0.450 0.900" size="0.400 0.350 0.900" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="14.712 0.450 0.900" size="0.400 0.350 0.900" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="14.712 0.810 0.900" size="0.380 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_035">
      <geom class="col" group="3" name="lm_035" type="cylinder" pos="17.841 1.231 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 1.231 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.841 1.231 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 1.231 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="box" pos="13.425 4.839 0.250" size="0.700 0.225 0.250" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="13.425 4.839 0.250" size="0.700 0.225 0.250" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="box" pos="12.857 1.514 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="12.857 1.514 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="13.117 1.514 0.500" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="cylinder" pos="17.841 5.874 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 5.874 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.841 5.874 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 5.874 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="cylinder" pos="7.805 6.848 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.805 6.848 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="box" pos="3.388 11.215 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="3.388 11.215 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="box" pos="0.850 9.828 0.300" size="0.750 1.000 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="0.900 9.828 0.220" size="0.700 1.000 0.220" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="0.140 9.828 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="0.400 9.828 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="cylinder" pos="7.431 7.398 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.431 7.398 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="5.300 12.147 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.300 12.147 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="cylinder" pos="3.988 8.659 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.988 8.659 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="13.104 9.765 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.104 9.765 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.104 9.765 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.104 9.765 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="8.522 10.388 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.522 10.388 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.522 10.388 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.522 10.388 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="cylinder" pos="9.976 7.523 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.976 7.523 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.976 7.523 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.976 7.523 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="9.415 11.872 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="9.415 11.822 0.210" size="0.450 0.400 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="9.415 12.222 0.450" size="0.450 0.100 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="9.045 11.822 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="9.785 11.822 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="13.954 8.375 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.954 8.375 0.450" size="0.350 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.954 8.375 0.150" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.954 8.375 0.750" size="0.360 0.025" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="17.841 8.389 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 8.389 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.841 8.389 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 8.389 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="13.954 10.325 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.954 10.325 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.954 10.325 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.954 10.325 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="3.758 16.465 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.758 16.465 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="1.852 16.215 0.400" size="0.950 0.425 0.400" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="1.852 16.165 0.210" size="0.950 0.375 0.210" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="1.852 16.540 0.400" size="0.950 0.100 0.400" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="0.982 16.165 0.300" size="0.080 0.375 0.300" rgba="0.096 0.496 0.160 1"/>
      <geom class="vis" group="1" type="box" pos="2.722 16.165 0.300" size="0.080 0.375 0.300" rgba="0.096 0.496 0.160 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="9.840 14.301 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="9.840 14.301 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="9.580 14.301 0.500" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="cylinder" pos="5.254 16.089 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.254 16.089 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.254 16.089 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.254 16.089 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="7.874 16.390 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="7.874 16.390 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="7.874 16.130 0.500" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="10.640 15.150 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.640 15.150 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.640 15.150 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.640 15.150 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="13.968 13.845 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="13.968 13.845 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="17.841 15.022 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 15.022 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.841 15.022 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.841 15.022 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="14.743 14.261 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.743 14.261 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.743 14.261 0.150" size="0.360 0.025" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.743 14.261 0.750" size="0.360 0.025" rgba="0.468 0.066 0.055 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
