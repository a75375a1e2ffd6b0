<mujoco model="house_0005">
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
    <light name="sun" pos="11.912 7.366 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="11.912 7.366 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="11.912 7.366 2.520" size="12.012 7.466 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="11.912 0.000 1.250" size="11.962 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="11.912 14.731 1.250" size="11.962 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.366 1.250" size="0.050 7.416 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="23.824 7.366 1.250" size="0.050 7.416 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.670 3.924 1.250" size="0.720 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.097 3.924 1.250" size="1.808 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="9.649 3.924 1.250" size="2.844 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="15.222 3.924 1.250" size="1.829 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="19.406 3.924 1.250" size="1.455 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_5" type="box" pos="22.818 3.924 1.250" size="1.056 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.789 8.093 1.250" size="0.839 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.019 8.093 1.250" size="1.490 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="7.940 8.093 1.250" size="1.530 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="11.329 8.093 1.250" size="0.958 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="14.925 8.093 1.250" size="1.738 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="19.925 8.093 1.250" size="2.362 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_6" type="box" pos="23.531 8.093 1.250" size="0.343 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.913 10.050 1.250" size="0.963 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.852 10.050 1.250" size="2.075 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="8.669 10.050 1.250" size="0.842 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="11.927 10.050 1.250" size="1.515 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="16.074 10.050 1.250" size="1.732 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="19.826 10.050 1.250" size="1.119 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_6" type="box" pos="22.859 10.050 1.250" size="1.014 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.811 1.962 1.250" size="0.050 2.012 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="9.639 1.962 1.250" size="0.050 2.012 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="14.131 1.962 1.250" size="0.050 2.012 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="19.066 0.588 1.250" size="0.050 0.638 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_1" type="box" pos="19.066 3.050 1.250" size="0.050 0.924 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="3.505 6.008 1.250" size="0.050 2.135 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="7.488 6.008 1.250" size="0.050 2.135 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="11.654 6.008 1.250" size="0.050 2.135 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_0" type="box" pos="15.168 6.008 1.250" size="0.050 2.135 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_5_0" type="box" pos="19.310 6.008 1.250" size="0.050 2.135 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.368 12.391 1.250" size="0.050 2.391 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="8.856 11.472 1.250" size="0.050 1.472 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_1" type="box" pos="8.856 14.313 1.250" size="0.050 0.469 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="12.325 12.391 1.250" size="0.050 2.391 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="16.361 12.391 1.250" size="0.050 2.391 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_5_0" type="box" pos="19.693 10.789 1.250" size="0.050 0.789 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_5_1" type="box" pos="19.693 13.630 1.250" size="0.050 1.152 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.549 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.609 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.079 8.093 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.430 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.490 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.960 8.093 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.390 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.450 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.920 8.093 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.207 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.267 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.737 8.093 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.583 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.643 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.113 8.093 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="22.207 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="23.267 8.093 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="22.737 8.093 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.796 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.856 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.326 10.050 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.847 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.907 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.377 10.050 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.432 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.492 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.962 10.050 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.362 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.422 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.892 10.050 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.726 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.786 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.256 10.050 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.865 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.925 10.050 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.395 10.050 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.310 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.370 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.840 3.924 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.825 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.885 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.355 3.924 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.412 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.472 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.942 3.924 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.971 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.031 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.501 3.924 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.781 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.841 3.924 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.311 3.924 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.066 1.147 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.066 2.207 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.066 1.677 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.856 12.864 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.856 13.924 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.856 13.394 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.693 11.498 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.693 12.558 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.693 12.028 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.405 1.962 0.001" size="2.405 1.962 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.405 1.962 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.405 0.053 1.250" size="2.355 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.660 3.871 1.250" size="0.610 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.585 3.871 1.250" size="1.176 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.758 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 1.962 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 1.962 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="7.225 1.962 0.001" size="2.414 1.962 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.225 1.962 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.225 0.053 1.250" size="2.364 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.323 3.871 1.250" size="0.462 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.257 3.871 1.250" size="1.332 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.864 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.586 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="11.885 1.962 0.001" size="2.246 1.962 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.885 1.962 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.885 0.053 1.250" size="2.196 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.031 3.871 1.250" size="1.342 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.797 3.871 1.250" size="0.284 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.692 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.078 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="16.598 1.962 0.001" size="2.468 1.962 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.598 1.962 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.598 0.053 1.250" size="2.418 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.556 3.871 1.250" size="1.375 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.543 3.871 1.250" size="0.472 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.184 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="19.013 0.578 1.250" size="0.003 0.528 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="19.013 3.060 1.250" size="0.003 0.814 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.556 3.854 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.556 3.854 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="18.996 3.060 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.996 3.060 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="21.445 1.962 0.001" size="2.379 1.962 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.445 1.962 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="21.445 0.053 1.250" size="2.329 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.929 3.871 1.250" size="0.813 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="22.828 3.871 1.250" size="0.946 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.119 0.578 1.250" size="0.003 0.528 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.119 3.060 1.250" size="0.003 0.814 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="23.771 1.962 1.250" size="0.003 1.912 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.136 3.060 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="19.136 3.060 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="1.752 6.008 0.001" size="1.752 2.085 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.752 6.008 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.660 3.977 1.250" size="0.610 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="2.932 3.977 1.250" size="0.522 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.779 8.040 1.250" size="0.729 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.052 8.040 1.250" size="0.403 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.452 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="5.496 6.008 0.001" size="1.992 2.085 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.496 6.008 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.670 3.977 1.250" size="1.115 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="7.181 3.977 1.250" size="0.257 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.472 8.040 1.250" size="0.918 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="6.984 8.040 1.250" size="0.454 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.558 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="7.435 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.575 6.008 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.575 6.008 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
      <geom class="vis" group="1" type="box" pos="4.472 8.023 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.472 8.023 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="9.571 6.008 0.001" size="2.083 2.085 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.571 6.008 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.571 3.977 1.250" size="2.033 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="8.444 8.040 1.250" size="0.906 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.047 8.040 1.250" size="0.557 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="7.541 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.601 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="9.571 3.994 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.571 3.994 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="11.584 6.008 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.584 6.008 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="13.411 6.008 0.001" size="1.757 2.085 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.411 6.008 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.038 3.977 1.250" size="0.334 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="14.315 3.977 1.250" size="0.803 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.935 8.040 1.250" size="0.232 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="14.213 8.040 1.250" size="0.906 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.707 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.115 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="14.315 3.994 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.315 3.994 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="15.098 6.008 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.098 6.008 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="17.239 6.008 0.001" size="2.071 2.085 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="17.239 6.008 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.075 3.977 1.250" size="0.856 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="18.666 3.977 1.250" size="0.594 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="15.881 8.040 1.250" size="0.662 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="18.471 8.040 1.250" size="0.789 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="15.221 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="19.257 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="21.567 6.008 0.001" size="2.257 2.085 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.567 6.008 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="20.051 3.977 1.250" size="0.691 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="22.828 3.977 1.250" size="0.946 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.764 8.040 1.250" size="1.404 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="23.541 8.040 1.250" size="0.233 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="19.363 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="23.771 6.008 1.250" size="0.003 2.035 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="11.912 9.072 0.001" size="11.912 0.979 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.912 9.072 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.779 8.146 1.250" size="0.729 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.019 8.146 1.250" size="1.370 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="7.940 8.146 1.250" size="1.410 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.329 8.146 1.250" size="0.838 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.925 8.146 1.250" size="1.618 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="19.925 8.146 1.250" size="2.242 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="23.541 8.146 1.250" size="0.233 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.903 9.997 1.250" size="0.853 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.852 9.997 1.250" size="1.955 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.669 9.997 1.250" size="0.722 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.927 9.997 1.250" size="1.395 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.074 9.997 1.250" size="1.612 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="19.826 9.997 1.250" size="0.999 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="22.869 9.997 1.250" size="0.904 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.072 1.250" size="0.003 0.929 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="23.771 9.072 1.250" size="0.003 0.929 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="2.184 12.391 0.001" size="2.184 2.341 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.184 12.391 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.903 10.103 1.250" size="0.853 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.607 10.103 1.250" size="0.711 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="2.184 14.678 1.250" size="2.134 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.315 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.298 12.391 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.298 12.391 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="6.612 12.391 0.001" size="2.244 2.341 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.612 12.391 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.612 10.103 1.250" size="1.195 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.377 10.103 1.250" size="0.430 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="6.612 14.678 1.250" size="2.194 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.421 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.803 11.462 1.250" size="0.003 1.362 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.803 14.323 1.250" size="0.003 0.359 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.612 10.120 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.612 10.120 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="10.591 12.391 0.001" size="1.734 2.341 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.591 12.391 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.149 10.103 1.250" size="0.243 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.403 10.103 1.250" size="0.872 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.591 14.678 1.250" size="1.684 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.909 11.462 1.250" size="0.003 1.362 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.909 14.323 1.250" size="0.003 0.359 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.272 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="14.343 12.391 0.001" size="2.018 2.341 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.343 12.391 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.848 10.103 1.250" size="0.474 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.386 10.103 1.250" size="0.924 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.343 14.678 1.250" size="1.968 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.378 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.308 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="18.027 12.391 0.001" size="1.666 2.341 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.027 12.391 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.048 10.103 1.250" size="0.638 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.235 10.103 1.250" size="0.409 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.027 14.678 1.250" size="1.616 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.414 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.640 10.779 1.250" size="0.003 0.679 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.640 13.640 1.250" size="0.003 1.042 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="21.758 12.391 0.001" size="2.065 2.341 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.758 12.391 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="20.284 10.103 1.250" size="0.541 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="22.869 10.103 1.250" size="0.904 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.758 14.678 1.250" size="2.015 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="19.746 10.779 1.250" size="0.003 0.679 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="19.746 13.640 1.250" size="0.003 1.042 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="23.771 12.391 1.250" size="0.003 2.291 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="cylinder" pos="4.411 1.505 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.411 1.505 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.411 1.505 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.411 1.505 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="cylinder" pos="4.536 2.909 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.536 2.909 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="box" pos="0.350 0.946 0.500" size="0.250 0.500 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 0.946 0.500" size="0.250 0.500 0.500" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 0.946 0.500" size="0.012 0.475 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="5.111 0.831 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.111 0.831 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="5.321 0.831 0.380" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.321 0.831 0.760" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.321 0.831 1.140" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.321 0.831 1.520" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="8.442 0.300 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.442 0.300 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.442 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.442 0.300 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="10.576 3.524 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.576 3.524 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="10.576 3.524 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.576 3.524 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="13.731 1.375 1.000" size="0.300 0.700 1.000" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="13.731 1.375 1.000" size="0.300 0.700 1.000" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="15.346 0.850 0.300" size="1.000 0.750 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="15.346 0.900 0.220" size="1.000 0.700 0.220" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="15.346 0.140 0.500" size="1.000 0.040 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="15.346 0.400 0.500" size="0.700 0.150 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="14.431 3.175 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.431 3.175 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.431 3.175 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.431 3.175 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="22.777 0.425 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="22.777 0.425 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="23.499 2.501 0.250" size="0.225 0.700 0.250" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="23.499 2.501 0.250" size="0.225 0.700 0.250" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="0.300 6.014 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.300 6.014 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.014 0.380" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.014 0.760" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.014 1.140" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 6.014 1.520" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="cylinder" pos="3.230 5.406 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.230 5.406 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="7.088 5.428 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.088 5.428 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="7.088 5.428 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.088 5.428 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="3.830 5.928 0.250" size="0.225 0.700 0.250" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.830 5.928 0.250" size="0.225 0.700 0.250" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="8.618 4.274 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="8.618 4.274 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="8.618 4.534 0.500" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="7.788 6.727 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.788 6.727 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.788 6.727 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.788 6.727 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="11.254 4.724 0.375" size="0.300 0.600 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="11.254 4.724 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="11.254 5.304 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="11.254 4.144 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="14.668 4.199 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.668 4.199 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="14.668 5.998 0.300" size="0.400 0.850 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="14.668 5.998 0.300" size="0.400 0.850 0.300" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="18.910 7.019 0.375" size="0.300 0.600 0.375" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="18.910 7.019 0.725" size="0.300 0.600 0.025" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="18.910 7.599 0.350" size="0.270 0.020 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.910 6.439 0.350" size="0.270 0.020 0.350" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="cylinder" pos="15.468 6.426 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.468 6.426 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.468 6.426 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.468 6.426 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="23.299 5.628 0.400" size="0.425 0.950 0.400" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="23.249 5.628 0.210" size="0.375 0.950 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="23.624 5.628 0.400" size="0.100 0.950 0.400" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="23.249 6.498 0.300" size="0.375 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="23.249 4.758 0.300" size="0.375 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="19.610 6.996 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.610 6.996 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.610 6.996 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.610 6.996 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="cylinder" pos="0.400 9.426 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 9.426 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 9.426 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 9.426 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="3.792 14.331 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.792 14.331 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="3.792 14.331 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.792 14.331 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="0.450 11.022 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 11.022 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 11.022 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 11.022 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="6.551 14.331 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.551 14.331 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.551 14.331 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.551 14.331 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="4.668 11.270 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="4.668 11.270 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="4.878 11.270 0.380" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.878 11.270 0.760" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.878 11.270 1.140" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.878 11.270 1.520" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="11.925 14.037 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.925 14.037 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="11.925 14.037 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.925 14.037 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="box" pos="11.975 11.175 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="11.975 11.175 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="11.715 11.175 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="11.715 11.175 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="11.715 11.175 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="cylinder" pos="15.311 14.331 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.311 14.331 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="15.311 14.331 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.311 14.331 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="16.036 11.423 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="16.036 11.423 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="cylinder" pos="17.063 14.331 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.063 14.331 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.063 14.331 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.063 14.331 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="16.661 12.738 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.661 12.738 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.661 12.738 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.661 12.738 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="cylinder" pos="23.549 13.953 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="23.549 13.953 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="21.321 14.206 0.400" size="0.950 0.425 0.400" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="21.321 14.156 0.210" size="0.950 0.375 0.210" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.321 14.531 0.400" size="0.950 0.100 0.400" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="20.451 14.156 0.300" size="0.080 0.375 0.300" rgba="0.400 0.400 0.416 1"/>
      <geom class="vis" group="1" type="box" pos="22.191 14.156 0.300" size="0.080 0.375 0.300" rgba="0.400 0.400 0.416 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
