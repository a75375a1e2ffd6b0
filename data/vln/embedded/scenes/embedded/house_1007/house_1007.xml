<mujoco model="house_1007">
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
    <light name="sun" pos="10.147 9.969 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.147 9.969 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.147 9.969 2.520" size="10.247 10.069 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.147 0.000 1.250" size="10.197 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.147 19.939 1.250" size="10.197 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 9.969 1.250" size="0.050 10.019 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="20.295 9.969 1.250" size="0.050 10.019 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.902 4.619 1.250" size="0.952 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.867 4.619 1.250" size="2.113 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="10.950 4.619 1.250" size="3.070 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="15.906 4.619 1.250" size="0.987 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="19.069 4.619 1.250" size="1.276 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.829 9.400 1.250" size="0.879 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.378 9.400 1.250" size="1.769 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="10.719 9.400 1.250" size="3.673 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="16.069 9.400 1.250" size="0.777 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="19.046 9.400 1.250" size="1.299 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.399 11.264 1.250" size="1.449 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.955 11.264 1.250" size="1.207 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="8.931 11.264 1.250" size="1.870 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="15.001 11.264 1.250" size="3.300 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="19.773 11.264 1.250" size="0.572 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="0.336 15.983 1.250" size="0.386 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="3.690 15.983 1.250" size="2.069 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="7.537 15.983 1.250" size="0.878 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="11.057 15.983 1.250" size="1.742 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="15.978 15.983 1.250" size="2.279 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_5" type="box" pos="19.751 15.983 1.250" size="0.594 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.233 2.309 1.250" size="0.050 2.359 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="8.734 0.459 1.250" size="0.050 0.509 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_1" type="box" pos="8.734 3.268 1.250" size="0.050 1.400 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="12.629 2.309 1.250" size="0.050 2.359 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="16.276 2.309 1.250" size="0.050 2.359 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="5.260 7.009 1.250" size="0.050 2.441 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="10.408 5.710 1.250" size="0.050 1.141 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_1" type="box" pos="10.408 8.600 1.250" size="0.050 0.850 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="16.151 7.009 1.250" size="0.050 2.441 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.061 13.624 1.250" size="0.050 2.409 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="9.969 12.363 1.250" size="0.050 1.149 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_1" type="box" pos="9.969 15.222 1.250" size="0.050 0.811 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="14.998 13.624 1.250" size="0.050 2.409 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="4.016 17.961 1.250" size="0.050 2.028 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="7.563 17.961 1.250" size="0.050 2.028 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="11.656 16.737 1.250" size="0.050 0.804 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_1" type="box" pos="11.656 19.215 1.250" size="0.050 0.774 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_4_0" type="box" pos="16.337 17.961 1.250" size="0.050 2.028 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.629 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.689 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.159 9.400 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.066 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.126 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.596 9.400 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.312 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.372 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.842 9.400 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.767 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.827 9.400 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.297 9.400 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.768 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.828 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.298 11.264 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.082 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.142 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.612 11.264 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.721 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.781 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.251 11.264 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.221 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.281 11.264 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.751 11.264 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.641 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.701 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.171 15.983 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.679 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.739 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.209 15.983 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.335 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.395 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.865 15.983 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.719 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.779 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.249 15.983 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.177 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.237 15.983 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.707 15.983 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.774 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.834 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.304 4.619 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.900 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.960 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.430 4.619 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.734 0.888 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.734 1.948 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.734 1.418 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.940 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.000 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.470 4.619 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.813 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.873 4.619 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.343 4.619 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.408 6.771 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.408 7.831 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.408 7.301 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.969 13.432 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.969 14.492 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.969 13.962 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.656 17.461 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.656 18.521 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.656 17.991 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.116 2.309 0.001" size="2.116 2.309 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.116 2.309 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.116 0.053 1.250" size="2.066 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.892 4.566 1.250" size="0.842 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.528 4.566 1.250" size="0.655 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.180 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.892 4.549 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.892 4.549 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="0.070 2.309 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 2.309 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="6.483 2.309 0.001" size="2.250 2.309 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.483 2.309 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.483 0.053 1.250" size="2.200 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.571 4.566 1.250" size="1.288 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.342 4.566 1.250" size="0.342 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.286 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.681 0.449 1.250" size="0.003 0.399 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.681 3.278 1.250" size="0.003 1.290 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.571 4.549 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.571 4.549 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="8.664 3.278 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.664 3.278 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="10.681 2.309 0.001" size="1.948 2.309 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.681 2.309 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.681 0.053 1.250" size="1.898 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="10.681 4.566 1.250" size="1.898 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.787 0.449 1.250" size="0.003 0.399 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.787 3.278 1.250" size="0.003 1.290 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.576 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.559 2.309 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.559 2.309 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="14.453 2.309 0.001" size="1.823 2.309 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.453 2.309 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.453 0.053 1.250" size="1.773 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.289 4.566 1.250" size="0.610 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="15.633 4.566 1.250" size="0.593 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.682 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="16.223 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="18.285 2.309 0.001" size="2.009 2.309 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.285 2.309 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="18.285 0.053 1.250" size="1.959 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.550 4.566 1.250" size="0.224 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.079 4.566 1.250" size="1.166 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.329 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.242 2.309 1.250" size="0.003 2.259 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.225 2.309 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.225 2.309 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.630 7.009 0.001" size="2.630 2.391 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.630 7.009 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.892 4.672 1.250" size="0.842 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.042 4.672 1.250" size="1.168 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.819 9.347 1.250" size="0.769 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="3.969 9.347 1.250" size="1.240 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 7.009 1.250" size="0.003 2.341 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.207 7.009 1.250" size="0.003 2.341 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 7.009 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 7.009 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="0.892 4.689 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.892 4.689 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="7.834 7.009 0.001" size="2.574 2.391 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.834 7.009 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.085 4.672 1.250" size="0.775 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.179 4.672 1.250" size="1.179 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.668 9.347 1.250" size="0.358 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.762 9.347 1.250" size="1.596 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.313 7.009 1.250" size="0.003 2.341 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.355 5.700 1.250" size="0.003 1.031 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.355 8.610 1.250" size="0.003 0.740 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="13.279 7.009 0.001" size="2.871 2.391 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.279 7.009 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.179 4.672 1.250" size="1.721 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.570 4.672 1.250" size="0.531 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.365 9.347 1.250" size="1.907 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.756 9.347 1.250" size="0.344 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.461 5.700 1.250" size="0.003 1.031 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.461 8.610 1.250" size="0.003 0.740 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.098 7.009 1.250" size="0.003 2.341 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.081 7.009 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.081 7.009 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="18.223 7.009 0.001" size="2.072 2.391 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.223 7.009 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.487 4.672 1.250" size="0.286 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="19.079 4.672 1.250" size="1.166 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.464 9.347 1.250" size="0.263 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="19.056 9.347 1.250" size="1.189 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.204 7.009 1.250" size="0.003 2.341 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.242 7.009 1.250" size="0.003 2.341 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="10.147 10.332 0.001" size="10.147 0.932 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.147 10.332 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.819 9.453 1.250" size="0.769 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.378 9.453 1.250" size="1.649 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.719 9.453 1.250" size="3.553 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.069 9.453 1.250" size="0.657 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="19.056 9.453 1.250" size="1.189 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="1.389 11.211 1.250" size="1.339 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.955 11.211 1.250" size="1.087 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.931 11.211 1.250" size="1.750 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.001 11.211 1.250" size="3.180 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="19.783 11.211 1.250" size="0.462 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.332 1.250" size="0.003 0.882 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.242 10.332 1.250" size="0.003 0.882 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.531 13.624 0.001" size="2.531 2.359 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.531 13.624 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.389 11.317 1.250" size="1.339 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.440 11.317 1.250" size="0.572 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.326 15.930 1.250" size="0.276 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.376 15.930 1.250" size="1.635 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.624 1.250" size="0.003 2.309 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.008 13.624 1.250" size="0.003 2.309 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="7.515 13.624 0.001" size="2.454 2.359 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.515 13.624 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.576 11.317 1.250" size="0.465 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.550 11.317 1.250" size="1.369 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.375 15.930 1.250" size="0.264 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.537 15.930 1.250" size="0.758 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.677 15.930 1.250" size="0.242 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.114 13.624 1.250" size="0.003 2.309 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.916 12.353 1.250" size="0.003 1.039 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.916 15.232 1.250" size="0.003 0.701 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="12.483 13.624 0.001" size="2.515 2.359 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.483 13.624 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.350 11.317 1.250" size="0.331 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.384 11.317 1.250" size="1.564 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.349 15.930 1.250" size="1.330 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.384 15.930 1.250" size="0.565 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.022 12.353 1.250" size="0.003 1.039 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.022 15.232 1.250" size="0.003 0.701 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.945 13.624 1.250" size="0.003 2.309 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.349 15.913 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.349 15.913 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
      <geom class="vis" group="1" type="box" pos="13.384 11.334 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.384 11.334 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="17.647 13.624 0.001" size="2.648 2.359 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="17.647 13.624 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.615 11.317 1.250" size="1.566 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="19.783 11.317 1.250" size="0.462 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.593 15.930 1.250" size="1.544 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="19.761 15.930 1.250" size="0.484 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.051 13.624 1.250" size="0.003 2.309 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="20.242 13.624 1.250" size="0.003 2.309 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.068 13.624 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.068 13.624 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="2.008 17.961 0.001" size="2.008 1.978 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.008 17.961 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.326 16.036 1.250" size="0.276 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="2.854 16.036 1.250" size="1.113 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="2.008 19.886 1.250" size="1.958 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.963 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.946 17.961 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.946 17.961 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="2.854 16.053 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.854 16.053 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="5.790 17.961 0.001" size="1.773 1.978 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.790 17.961 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.853 16.036 1.250" size="0.786 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.146 16.036 1.250" size="0.367 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.790 19.886 1.250" size="1.723 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.069 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.510 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.493 17.961 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.493 17.961 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="9.610 17.961 0.001" size="2.046 1.978 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.610 17.961 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.954 16.036 1.250" size="0.341 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="10.521 16.036 1.250" size="1.085 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="9.610 19.886 1.250" size="1.996 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="7.616 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.603 16.727 1.250" size="0.003 0.694 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.603 19.225 1.250" size="0.003 0.664 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="10.521 16.053 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.521 16.053 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="13.997 17.961 0.001" size="2.340 1.978 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.997 17.961 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.193 16.036 1.250" size="0.486 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.053 16.036 1.250" size="1.234 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.997 19.886 1.250" size="2.290 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.709 16.727 1.250" size="0.003 0.694 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.709 19.225 1.250" size="0.003 0.664 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.284 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.053 16.053 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.053 16.053 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="18.316 17.961 0.001" size="1.979 1.978 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.316 17.961 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.262 16.036 1.250" size="0.875 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.761 16.036 1.250" size="0.484 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.316 19.886 1.250" size="1.929 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.390 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.242 17.961 1.250" size="0.003 1.928 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.225 17.961 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.225 17.961 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="0.400 3.113 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 3.113 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 3.113 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 3.113 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="3.908 1.325 0.250" size="0.225 0.700 0.250" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.908 1.325 0.250" size="0.225 0.700 0.250" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="0.698 0.450 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.698 0.450 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.698 0.450 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.698 0.450 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="4.633 1.604 0.375" size="0.300 0.600 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="4.633 1.604 0.725" size="0.300 0.600 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="4.633 1.024 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="4.633 2.184 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="6.471 0.300 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="6.471 0.300 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="6.471 0.510 0.380" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="6.471 0.510 0.760" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="6.471 0.510 1.140" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="6.471 0.510 1.520" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="11.476 4.344 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.476 4.344 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="12.279 2.599 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="12.279 2.599 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="12.019 2.599 0.300" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="12.019 2.599 0.600" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="12.019 2.599 0.900" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="11.511 0.550 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="11.511 0.600 0.210" size="0.450 0.400 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="11.511 0.200 0.450" size="0.450 0.100 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="11.881 0.600 0.300" size="0.080 0.400 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.141 0.600 0.300" size="0.080 0.400 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="15.545 0.450 0.450" size="0.350 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.545 0.450 0.450" size="0.350 0.450" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.545 0.450 0.150" size="0.360 0.025" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.545 0.450 0.750" size="0.360 0.025" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="13.819 0.450 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.819 0.450 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.819 0.450 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.819 0.450 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="13.179 2.777 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="13.229 2.777 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="12.829 2.777 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="13.229 2.407 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="13.229 3.147 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="19.895 3.286 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.895 3.286 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="19.895 3.286 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.895 3.286 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="18.628 0.400 1.000" size="0.700 0.300 1.000" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="18.628 0.400 1.000" size="0.700 0.300 1.000" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="16.676 1.135 0.375" size="0.300 0.600 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.676 1.135 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="16.676 0.555 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.676 1.715 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="4.960 6.264 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.960 6.264 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.960 6.264 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.960 6.264 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="0.500 6.208 0.375" size="0.400 0.650 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="0.500 6.208 0.725" size="0.400 0.650 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="0.160 5.618 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="0.840 5.618 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="0.160 6.798 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="0.840 6.798 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="4.960 7.884 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.960 7.884 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.960 7.884 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.960 7.884 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="5.560 7.153 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.560 7.153 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.560 7.153 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.560 7.153 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="9.243 9.000 0.375" size="0.600 0.300 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.243 9.000 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="8.663 9.000 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="9.823 9.000 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="9.858 5.544 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="9.808 5.544 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="10.208 5.544 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="9.808 5.914 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="9.808 5.174 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="11.819 9.075 0.250" size="0.700 0.225 0.250" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="11.819 9.075 0.250" size="0.700 0.225 0.250" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="15.651 7.201 0.250" size="0.400 0.900 0.250" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="15.651 7.201 0.250" size="0.400 0.900 0.250" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="19.995 7.215 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="19.995 7.215 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="19.785 7.215 0.380" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="19.785 7.215 0.760" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="19.785 7.215 1.140" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="19.785 7.215 1.520" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="16.651 7.153 0.375" size="0.400 0.650 0.375" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="16.651 7.153 0.725" size="0.400 0.650 0.025" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="16.311 6.563 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="16.991 6.563 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="16.311 7.743 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="16.991 7.743 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="19.895 5.424 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.895 5.424 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="19.895 5.424 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.895 5.424 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="0.400 10.439 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 10.439 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 10.439 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 10.439 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="cylinder" pos="0.554 11.714 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.554 11.714 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.554 11.714 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.554 11.714 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="box" pos="3.306 15.483 0.375" size="0.650 0.400 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="3.306 15.483 0.725" size="0.650 0.400 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="2.716 15.823 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="2.716 15.143 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="3.896 15.823 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="3.896 15.143 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="box" pos="8.422 11.664 0.375" size="0.600 0.300 0.375" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="8.422 11.664 0.725" size="0.600 0.300 0.025" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="9.002 11.664 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="7.842 11.664 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="cylinder" pos="5.461 14.189 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.461 14.189 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.461 14.189 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.461 14.189 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="cylinder" pos="11.093 15.708 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.093 15.708 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="cylinder" pos="14.698 14.205 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.698 14.205 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.698 14.205 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.698 14.205 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="15.398 14.901 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.398 14.901 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="15.398 14.901 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.398 14.901 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="cylinder" pos="15.889 11.564 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.889 11.564 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.889 11.564 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.889 11.564 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="cylinder" pos="19.995 13.964 0.850" size="0.200 0.850" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.995 13.964 0.020" size="0.140 0.020" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.995 13.964 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.995 13.964 1.550" size="0.200 0.150" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="cylinder" pos="0.400 17.961 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 17.961 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 17.961 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 17.961 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="3.616 18.696 0.375" size="0.300 0.600 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="3.616 18.696 0.725" size="0.300 0.600 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="3.616 19.276 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="3.616 18.116 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="cylinder" pos="1.268 19.639 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.268 19.639 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="1.268 19.639 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="1.268 19.639 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="cylinder" pos="6.656 19.539 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.656 19.539 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.656 19.539 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.656 19.539 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="4.866 18.351 0.300" size="0.750 1.000 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="4.916 18.351 0.220" size="0.700 1.000 0.220" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="4.156 18.351 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="4.416 18.351 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="cylinder" pos="8.367 19.664 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.367 19.664 0.500" size="0.175 0.500" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="cylinder" pos="7.963 18.354 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.963 18.354 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="7.963 18.354 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.963 18.354 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="cylinder" pos="10.717 19.539 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.717 19.539 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="10.717 19.539 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.717 19.539 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="cylinder" pos="14.469 19.639 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.469 19.639 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.469 19.639 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.469 19.639 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="box" pos="15.987 17.327 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="15.987 17.327 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="15.727 17.327 0.300" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="15.727 17.327 0.600" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="15.727 17.327 0.900" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="cylinder" pos="13.145 19.539 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.145 19.539 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.145 19.539 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.145 19.539 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="box" pos="16.637 18.359 0.950" size="0.200 0.600 0.950" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="16.637 18.359 0.950" size="0.200 0.600 0.950" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="16.847 18.359 0.380" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="16.847 18.359 0.760" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="16.847 18.359 1.140" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="16.847 18.359 1.520" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
