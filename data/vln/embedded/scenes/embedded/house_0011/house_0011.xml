<mujoco model="house_0011">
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
    <light name="sun" pos="10.757 10.498 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.757 10.498 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.757 10.498 2.520" size="10.857 10.598 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.757 0.000 1.250" size="10.807 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.757 20.996 1.250" size="10.807 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 10.498 1.250" size="0.050 10.548 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.513 10.498 1.250" size="0.050 10.548 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="1.009 4.921 1.250" size="1.059 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.164 4.921 1.250" size="1.196 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="8.382 4.921 1.250" size="2.122 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="12.565 4.921 1.250" size="1.161 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="16.393 4.921 1.250" size="1.767 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_5" type="box" pos="20.312 4.921 1.250" size="1.251 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.438 9.276 1.250" size="0.488 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="3.980 9.276 1.250" size="2.155 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="8.480 9.276 1.250" size="1.445 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="12.782 9.276 1.250" size="1.957 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="17.212 9.276 1.250" size="1.573 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="20.624 9.276 1.250" size="0.939 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.785 11.125 1.250" size="1.835 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="5.973 11.125 1.250" size="1.452 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.711 11.125 1.250" size="1.385 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="15.406 11.125 1.250" size="3.410 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="20.640 11.125 1.250" size="0.923 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="0.781 16.303 1.250" size="0.831 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="5.268 16.303 1.250" size="2.756 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="9.991 16.303 1.250" size="1.067 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="14.354 16.303 1.250" size="2.397 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="19.607 16.303 1.250" size="1.956 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.347 2.461 1.250" size="0.050 2.511 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="7.936 2.461 1.250" size="0.050 2.511 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="12.236 1.461 1.250" size="0.050 1.511 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="12.236 4.421 1.250" size="0.050 0.550 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="17.508 1.260 1.250" size="0.050 1.310 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_1" type="box" pos="17.508 4.220 1.250" size="0.050 0.751 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="4.686 7.098 1.250" size="0.050 2.227 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="8.244 7.098 1.250" size="0.050 2.227 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="12.126 5.917 1.250" size="0.050 1.046 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_1" type="box" pos="12.126 8.594 1.250" size="0.050 0.731 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_0" type="box" pos="16.607 5.734 1.250" size="0.050 0.863 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_1" type="box" pos="16.607 8.411 1.250" size="0.050 0.914 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.708 13.714 1.250" size="0.050 2.639 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="10.215 13.714 1.250" size="0.050 2.639 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="15.844 13.714 1.250" size="0.050 2.639 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="5.728 18.650 1.250" size="0.050 2.397 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="10.388 17.800 1.250" size="0.050 1.547 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="10.388 20.647 1.250" size="0.050 0.400 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="15.929 16.949 1.250" size="0.050 0.696 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_1" type="box" pos="15.929 19.796 1.250" size="0.050 1.251 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="0.845 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.905 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.375 9.276 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.054 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.114 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.584 9.276 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.845 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.905 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.375 9.276 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.659 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.719 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.189 9.276 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.704 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.764 9.276 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.234 9.276 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.540 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.600 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.070 11.125 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.345 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.405 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.875 11.125 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.016 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.076 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.546 11.125 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.736 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.796 11.125 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.266 11.125 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.532 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.592 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.062 16.303 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.944 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.004 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.474 16.303 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.978 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.038 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.508 16.303 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.671 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.731 16.303 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.201 16.303 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.987 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.047 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.517 4.921 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.280 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.340 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.810 4.921 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.424 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.484 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.954 4.921 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.646 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.706 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.176 4.921 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.081 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.141 4.921 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.611 4.921 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.236 2.891 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.236 3.951 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.236 3.421 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.508 2.490 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.508 3.550 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.508 3.020 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.126 6.883 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.126 7.943 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.126 7.413 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.607 6.517 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.607 7.577 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.607 7.047 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.388 19.267 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.388 20.327 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.388 19.797 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.929 17.565 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.929 18.625 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.929 18.095 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.174 2.461 0.001" size="2.174 2.461 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.174 2.461 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.174 0.053 1.250" size="2.124 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.999 4.868 1.250" size="0.949 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="3.692 4.868 1.250" size="0.605 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.461 1.250" size="0.003 2.411 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.294 2.461 1.250" size="0.003 2.411 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="6.142 2.461 0.001" size="1.794 2.461 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.142 2.461 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.142 0.053 1.250" size="1.744 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.819 4.868 1.250" size="0.421 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.133 4.868 1.250" size="0.753 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.400 2.461 1.250" size="0.003 2.411 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.883 2.461 1.250" size="0.003 2.411 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.866 2.461 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.866 2.461 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
      <geom class="vis" group="1" type="box" pos="6.142 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.142 0.070 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="10.086 2.461 0.001" size="2.150 2.461 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.086 2.461 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.086 0.053 1.250" size="2.100 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="9.185 4.868 1.250" size="1.199 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.855 4.868 1.250" size="0.331 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="7.989 2.461 1.250" size="0.003 2.411 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="12.183 1.451 1.250" size="0.003 1.401 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="12.183 4.431 1.250" size="0.003 0.440 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.086 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.086 0.070 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="8.006 2.461 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.006 2.461 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="14.872 2.461 0.001" size="2.636 2.461 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.872 2.461 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.872 0.053 1.250" size="2.586 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.946 4.868 1.250" size="0.660 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="16.102 4.868 1.250" size="1.356 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.289 1.451 1.250" size="0.003 1.401 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.289 4.431 1.250" size="0.003 0.440 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="17.455 1.250 1.250" size="0.003 1.200 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="17.455 4.230 1.250" size="0.003 0.641 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="14.872 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.872 0.070 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="16.102 4.851 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.102 4.851 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="19.511 2.461 0.001" size="2.003 2.461 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.511 2.461 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.511 0.053 1.250" size="1.953 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.799 4.868 1.250" size="0.241 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.322 4.868 1.250" size="1.141 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.561 1.250 1.250" size="0.003 1.200 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.561 4.230 1.250" size="0.003 0.641 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.460 2.461 1.250" size="0.003 2.411 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.443 2.461 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.443 2.461 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.343 7.098 0.001" size="2.343 2.177 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.343 7.098 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.999 4.974 1.250" size="0.949 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.862 4.974 1.250" size="0.774 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.428 9.223 1.250" size="0.378 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.291 9.223 1.250" size="1.345 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 7.098 1.250" size="0.003 2.127 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.633 7.098 1.250" size="0.003 2.127 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="6.465 7.098 0.001" size="1.779 2.177 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.465 7.098 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.988 4.974 1.250" size="0.252 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.287 4.974 1.250" size="0.907 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.375 9.223 1.250" size="0.639 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.674 9.223 1.250" size="0.520 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.739 7.098 1.250" size="0.003 2.127 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.191 7.098 1.250" size="0.003 2.127 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="10.185 7.098 0.001" size="1.941 2.177 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.185 7.098 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.339 4.974 1.250" size="1.045 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.800 4.974 1.250" size="0.276 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="9.049 9.223 1.250" size="0.756 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.510 9.223 1.250" size="0.566 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.297 7.098 1.250" size="0.003 2.127 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.073 5.907 1.250" size="0.003 0.936 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.073 8.604 1.250" size="0.003 0.621 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="14.366 7.098 0.001" size="2.241 2.177 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.366 7.098 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.891 4.974 1.250" size="0.715 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.651 4.974 1.250" size="0.906 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.398 9.223 1.250" size="1.222 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.158 9.223 1.250" size="0.399 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.179 5.907 1.250" size="0.003 0.936 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.179 8.604 1.250" size="0.003 0.621 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.554 5.724 1.250" size="0.003 0.753 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.554 8.421 1.250" size="0.003 0.804 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.537 8.421 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.537 8.421 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="13.398 9.206 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.398 9.206 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="19.060 7.098 0.001" size="2.453 2.177 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.060 7.098 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.349 4.974 1.250" size="0.692 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.322 4.974 1.250" size="1.141 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.661 9.223 1.250" size="1.004 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.634 9.223 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.660 5.724 1.250" size="0.003 0.753 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.660 8.421 1.250" size="0.003 0.804 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.460 7.098 1.250" size="0.003 2.127 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="10.757 10.200 0.001" size="10.757 0.925 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.757 10.200 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.428 9.329 1.250" size="0.378 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.980 9.329 1.250" size="2.035 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="8.480 9.329 1.250" size="1.325 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="12.782 9.329 1.250" size="1.837 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.212 9.329 1.250" size="1.453 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.634 9.329 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="1.775 11.072 1.250" size="1.725 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="5.973 11.072 1.250" size="1.332 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="9.711 11.072 1.250" size="1.265 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="15.406 11.072 1.250" size="3.290 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.650 11.072 1.250" size="0.813 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.200 1.250" size="0.003 0.875 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.460 10.200 1.250" size="0.003 0.875 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.443 10.200 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.443 10.200 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="0.070 10.200 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 10.200 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="2.854 13.714 0.001" size="2.854 2.589 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.854 13.714 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.775 11.178 1.250" size="1.725 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.149 11.178 1.250" size="0.509 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.771 16.250 1.250" size="0.721 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.145 16.250 1.250" size="1.513 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.655 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.145 16.233 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.145 16.233 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="7.962 13.714 0.001" size="2.254 2.589 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.962 13.714 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.532 11.178 1.250" size="0.774 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.305 11.178 1.250" size="0.860 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="6.831 16.250 1.250" size="1.073 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.604 16.250 1.250" size="0.561 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.761 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.162 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.305 11.195 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.305 11.195 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="10.145 13.714 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.145 13.714 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="13.029 13.714 0.001" size="2.814 2.589 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.029 13.714 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.621 11.178 1.250" size="0.356 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.955 11.178 1.250" size="1.839 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.601 16.250 1.250" size="0.336 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.936 16.250 1.250" size="1.858 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.268 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.791 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.285 13.714 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.285 13.714 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="18.678 13.714 0.001" size="2.835 2.589 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.678 13.714 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.295 11.178 1.250" size="1.401 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.650 11.178 1.250" size="0.813 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.262 16.250 1.250" size="0.369 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="19.617 16.250 1.250" size="1.846 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="15.897 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.460 13.714 1.250" size="0.003 2.539 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="2.864 18.650 0.001" size="2.864 2.347 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.864 18.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.771 16.356 1.250" size="0.721 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.155 16.356 1.250" size="1.523 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="2.864 20.943 1.250" size="2.814 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 18.650 1.250" size="0.003 2.297 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.675 18.650 1.250" size="0.003 2.297 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="8.058 18.650 0.001" size="2.330 2.347 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.058 18.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.841 16.356 1.250" size="1.063 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.691 16.356 1.250" size="0.647 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.058 20.943 1.250" size="2.280 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.781 18.650 1.250" size="0.003 2.297 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.335 17.790 1.250" size="0.003 1.437 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.335 20.657 1.250" size="0.003 0.290 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="13.158 18.650 0.001" size="2.771 2.347 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.158 18.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.688 16.356 1.250" size="0.250 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.979 16.356 1.250" size="1.901 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.158 20.943 1.250" size="2.721 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.441 17.790 1.250" size="0.003 1.437 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.441 20.657 1.250" size="0.003 0.290 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="15.876 16.939 1.250" size="0.003 0.586 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="15.876 19.806 1.250" size="0.003 1.141 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="18.721 18.650 0.001" size="2.792 2.347 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.721 18.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.305 16.356 1.250" size="0.326 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.617 16.356 1.250" size="1.846 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.721 20.943 1.250" size="2.742 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.982 16.939 1.250" size="0.003 0.586 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.982 19.806 1.250" size="0.003 1.141 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="21.460 18.650 1.250" size="0.003 2.297 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.721 20.926 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.721 20.926 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="0.400 1.319 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 1.319 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 1.319 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 1.319 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="0.425 3.639 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="0.425 3.639 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="3.922 3.105 0.450" size="0.325 0.325 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="3.922 3.105 0.450" size="0.325 0.325 0.450" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="5.595 0.400 0.375" size="0.600 0.300 0.375" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.595 0.400 0.725" size="0.600 0.300 0.025" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="6.175 0.400 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="5.015 0.400 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="7.611 1.980 0.300" size="0.225 0.250 0.300" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="7.611 1.980 0.300" size="0.225 0.250 0.300" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="11.961 2.030 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.961 2.030 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="8.361 2.531 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="8.361 2.531 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="9.594 0.500 0.300" size="0.850 0.400 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="9.594 0.500 0.300" size="0.850 0.400 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="12.511 0.987 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.511 0.987 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="16.134 0.550 0.450" size="0.450 0.450 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="16.134 0.600 0.210" size="0.450 0.400 0.210" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="16.134 0.200 0.450" size="0.450 0.100 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="16.504 0.600 0.300" size="0.080 0.400 0.300" rgba="0.784 0.400 0.040 1"/>
      <geom class="vis" group="1" type="box" pos="15.764 0.600 0.300" size="0.080 0.400 0.300" rgba="0.784 0.400 0.040 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="16.360 4.596 0.300" size="0.250 0.225 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="16.360 4.596 0.300" size="0.250 0.225 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="19.040 0.400 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.040 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="19.040 0.400 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.040 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="21.013 1.651 0.300" size="0.400 0.850 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="21.013 1.651 0.300" size="0.400 0.850 0.300" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="4.236 7.555 0.900" size="0.350 0.400 0.900" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="4.236 7.555 0.900" size="0.350 0.400 0.900" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="3.876 7.555 0.900" size="0.012 0.380 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="0.450 6.955 0.900" size="0.350 0.400 0.900" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.450 6.955 0.900" size="0.350 0.400 0.900" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.810 6.955 0.900" size="0.012 0.380 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="0.450 5.477 0.450" size="0.350 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 5.477 0.450" size="0.350 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 5.477 0.150" size="0.360 0.025" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 5.477 0.750" size="0.360 0.025" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="5.011 6.717 0.300" size="0.225 0.250 0.300" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="5.011 6.717 0.300" size="0.225 0.250 0.300" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="4.961 8.563 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.961 8.563 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="8.644 7.369 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.644 7.369 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="8.644 7.369 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.644 7.369 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="13.247 8.951 0.300" size="0.250 0.225 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="13.247 8.951 0.300" size="0.250 0.225 0.300" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="12.600 5.246 0.300" size="0.250 0.225 0.300" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="12.600 5.246 0.300" size="0.250 0.225 0.300" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="box" pos="21.113 6.076 1.000" size="0.300 0.700 1.000" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="21.113 6.076 1.000" size="0.300 0.700 1.000" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="16.932 8.688 0.300" size="0.225 0.250 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.932 8.688 0.300" size="0.225 0.250 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="20.963 8.086 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="20.913 8.086 0.210" size="0.400 0.450 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="21.313 8.086 0.450" size="0.100 0.450 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="20.913 8.456 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.913 7.716 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="8.579 9.551 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.579 9.551 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="21.238 9.882 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.238 9.882 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="0.325 14.476 0.300" size="0.225 0.250 0.300" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.325 14.476 0.300" size="0.225 0.250 0.300" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="cylinder" pos="5.408 14.688 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.408 14.688 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.408 14.688 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.408 14.688 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="box" pos="0.571 11.450 0.300" size="0.250 0.225 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="0.571 11.450 0.300" size="0.250 0.225 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="box" pos="3.907 15.953 0.600" size="0.500 0.250 0.600" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="3.907 15.953 0.600" size="0.500 0.250 0.600" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="3.907 15.693 0.300" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="3.907 15.693 0.600" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="3.907 15.693 0.900" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="box" pos="9.715 13.916 0.300" size="0.400 0.850 0.300" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.715 13.916 0.300" size="0.400 0.850 0.300" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="6.133 14.623 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="6.133 14.623 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="15.494 15.406 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="15.494 15.406 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="15.234 15.406 0.500" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="13.713 11.650 0.400" size="0.950 0.425 0.400" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="13.713 11.700 0.210" size="0.950 0.375 0.210" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="13.713 11.325 0.400" size="0.950 0.100 0.400" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="14.583 11.700 0.300" size="0.080 0.375 0.300" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="12.843 11.700 0.300" size="0.080 0.375 0.300" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="box" pos="10.565 13.795 0.500" size="0.250 0.500 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="10.565 13.795 0.500" size="0.250 0.500 0.500" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="10.825 13.795 0.500" size="0.012 0.475 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="cylinder" pos="12.961 16.003 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.961 16.003 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.961 16.003 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.961 16.003 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="19.599 15.903 0.600" size="0.750 0.300 0.600" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="19.599 15.903 0.600" size="0.750 0.300 0.600" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="box" pos="16.344 12.535 0.375" size="0.400 0.650 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.344 12.535 0.725" size="0.400 0.650 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="16.004 11.945 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.684 11.945 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.004 13.125 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="16.684 13.125 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="box" pos="20.988 12.366 0.400" size="0.425 0.950 0.400" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="20.938 12.366 0.210" size="0.375 0.950 0.210" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.313 12.366 0.400" size="0.100 0.950 0.400" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="20.938 13.236 0.300" size="0.375 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
      <geom class="vis" group="1" type="box" pos="20.938 11.496 0.300" size="0.375 0.080 0.300" rgba="0.400 0.400 0.416 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="cylinder" pos="17.796 11.425 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.796 11.425 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.796 11.425 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.796 11.425 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="box" pos="4.611 16.628 0.250" size="0.700 0.225 0.250" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="4.611 16.628 0.250" size="0.700 0.225 0.250" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="cylinder" pos="3.925 20.546 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.925 20.546 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.925 20.546 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.925 20.546 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="box" pos="0.500 18.889 0.250" size="0.400 0.900 0.250" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="0.500 18.889 0.250" size="0.400 0.900 0.250" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="cylinder" pos="5.328 20.425 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.328 20.425 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.328 20.425 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.328 20.425 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_090">
      <geom class="col" group="3" name="lm_090" type="box" pos="6.278 19.216 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="6.328 19.216 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="5.928 19.216 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="6.328 18.846 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="6.328 19.586 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_091">
      <geom class="col" group="3" name="lm_091" type="box" pos="10.038 17.128 0.500" size="0.250 0.500 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="10.038 17.128 0.500" size="0.250 0.500 0.500" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="9.778 17.128 0.500" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_092">
      <geom class="col" group="3" name="lm_092" type="cylinder" pos="13.777 20.596 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.777 20.596 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.777 20.596 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.777 20.596 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_093">
      <geom class="col" group="3" name="lm_093" type="cylinder" pos="15.427 16.603 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.427 16.603 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.427 16.603 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.427 16.603 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_094">
      <geom class="col" group="3" name="lm_094" type="cylinder" pos="12.110 20.696 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.110 20.696 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.110 20.696 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.110 20.696 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_095">
      <geom class="col" group="3" name="lm_095" type="box" pos="19.850 20.496 0.375" size="0.650 0.400 0.375" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="19.850 20.496 0.725" size="0.650 0.400 0.025" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="19.260 20.836 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="19.260 20.156 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="20.440 20.836 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="20.440 20.156 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_096">
      <geom class="col" group="3" name="lm_096" type="cylinder" pos="20.398 16.703 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.398 16.703 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="20.398 16.703 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.398 16.703 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_097">
      <geom class="col" group="3" name="lm_097" type="cylinder" pos="19.006 16.578 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.006 16.578 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
