<mujoco model="house_0001">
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
    <light name="sun" pos="11.102 10.544 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="11.102 10.544 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="11.102 10.544 2.520" size="11.202 10.644 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="11.102 0.000 1.250" size="11.152 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="11.102 21.088 1.250" size="11.152 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 10.544 1.250" size="0.050 10.594 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="22.204 10.544 1.250" size="0.050 10.594 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.804 4.004 1.250" size="0.854 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="5.050 4.004 1.250" size="2.493 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="10.261 4.004 1.250" size="1.819 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="16.054 4.004 1.250" size="3.074 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="21.141 4.004 1.250" size="1.113 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.951 9.295 1.250" size="1.001 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="5.287 9.295 1.250" size="2.436 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="10.531 9.295 1.250" size="1.908 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="16.643 9.295 1.250" size="3.305 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="21.551 9.295 1.250" size="0.703 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.038 11.261 1.250" size="1.088 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.333 11.261 1.250" size="1.307 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="8.421 11.261 1.250" size="1.881 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="13.794 11.261 1.250" size="2.593 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="18.509 11.261 1.250" size="1.222 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="21.443 11.261 1.250" size="0.812 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="1.184 16.310 1.250" size="1.234 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="4.978 16.310 1.250" size="1.659 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="11.131 16.310 1.250" size="3.594 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="17.586 16.310 1.250" size="1.961 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="21.351 16.310 1.250" size="0.904 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.260 2.002 1.250" size="0.050 2.052 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="9.191 2.002 1.250" size="0.050 2.052 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="13.822 0.400 1.250" size="0.050 0.450 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="13.822 2.902 1.250" size="0.050 1.153 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="17.813 1.064 1.250" size="0.050 1.114 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_1" type="box" pos="17.813 3.566 1.250" size="0.050 0.488 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="5.715 6.650 1.250" size="0.050 2.696 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="10.831 6.650 1.250" size="0.050 2.696 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="16.090 4.934 1.250" size="0.050 0.980 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_1" type="box" pos="16.090 8.080 1.250" size="0.050 1.266 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.924 12.539 1.250" size="0.050 1.328 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_1" type="box" pos="4.924 15.564 1.250" size="0.050 0.797 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="9.075 13.785 1.250" size="0.050 2.575 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="12.996 13.785 1.250" size="0.050 2.575 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="18.166 13.785 1.250" size="0.050 2.575 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="5.278 16.595 1.250" size="0.050 0.334 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_1" type="box" pos="5.278 19.483 1.250" size="0.050 1.654 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="11.080 17.609 1.250" size="0.050 1.349 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="11.080 20.498 1.250" size="0.050 0.640 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="16.435 16.935 1.250" size="0.050 0.675 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_1" type="box" pos="16.435 19.824 1.250" size="0.050 1.314 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.871 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.931 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.401 9.295 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.644 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.704 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.174 9.295 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.359 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.419 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.889 9.295 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.868 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.928 9.295 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.398 9.295 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.046 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.106 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.576 11.261 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.560 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.620 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.090 11.261 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.221 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.281 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.751 11.261 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.307 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.367 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.837 11.261 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.651 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.711 11.261 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.181 11.261 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.338 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.398 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.868 16.310 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.557 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.617 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.087 16.310 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.645 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.705 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.175 16.310 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.467 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.527 16.310 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.997 16.310 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.577 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.637 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.107 4.004 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.463 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.523 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.993 4.004 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.000 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.060 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.530 4.004 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.822 0.769 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.822 1.829 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.822 1.299 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.049 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.109 4.004 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.579 4.004 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.813 2.097 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.813 3.157 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.813 2.627 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.090 5.834 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.090 6.894 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.090 6.364 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.924 13.787 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.924 14.847 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.924 14.317 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.278 16.849 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.278 17.909 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.278 17.379 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.080 18.878 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.080 19.938 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.080 19.408 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.435 17.530 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.435 18.590 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.435 18.060 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.130 2.002 0.001" size="2.130 2.002 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.130 2.002 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.130 0.053 1.250" size="2.080 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.794 3.951 1.250" size="0.744 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.444 3.951 1.250" size="0.767 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.002 1.250" size="0.003 1.952 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.207 2.002 1.250" size="0.003 1.952 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="6.725 2.002 0.001" size="2.465 2.002 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.725 2.002 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.725 0.053 1.250" size="2.415 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="5.866 3.951 1.250" size="1.556 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.852 3.951 1.250" size="0.289 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.313 2.002 1.250" size="0.003 1.952 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="9.138 2.002 1.250" size="0.003 1.952 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="11.506 2.002 0.001" size="2.316 2.002 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.506 2.002 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.506 0.053 1.250" size="2.266 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="10.600 3.951 1.250" size="1.359 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.436 3.951 1.250" size="0.336 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="9.244 2.002 1.250" size="0.003 1.952 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.769 0.390 1.250" size="0.003 0.340 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.769 2.912 1.250" size="0.003 1.043 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="11.506 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.506 0.070 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="15.818 2.002 0.001" size="1.996 2.002 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.818 2.002 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.818 0.053 1.250" size="1.946 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.818 3.951 1.250" size="1.946 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.875 0.390 1.250" size="0.003 0.340 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.875 2.912 1.250" size="0.003 1.043 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.760 1.054 1.250" size="0.003 1.004 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.760 3.576 1.250" size="0.003 0.378 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="20.009 2.002 0.001" size="2.196 2.002 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.009 2.002 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="20.009 0.053 1.250" size="2.146 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.436 3.951 1.250" size="0.573 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.151 3.951 1.250" size="1.003 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.866 1.054 1.250" size="0.003 1.004 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.866 3.576 1.250" size="0.003 0.378 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.151 2.002 1.250" size="0.003 1.952 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.858 6.650 0.001" size="2.858 2.646 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.858 6.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.794 4.057 1.250" size="0.744 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.171 4.057 1.250" size="1.494 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.941 9.242 1.250" size="0.891 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.318 9.242 1.250" size="1.347 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.650 1.250" size="0.003 2.596 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.662 6.650 1.250" size="0.003 2.596 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 6.650 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 6.650 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="8.273 6.650 0.001" size="2.558 2.646 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.273 6.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.594 4.057 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.672 4.057 1.250" size="1.109 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.684 9.242 1.250" size="0.919 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.762 9.242 1.250" size="1.019 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.768 6.650 1.250" size="0.003 2.596 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.778 6.650 1.250" size="0.003 2.596 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.761 6.650 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.761 6.650 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="13.461 6.650 0.001" size="2.629 2.646 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.461 6.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.420 4.057 1.250" size="0.539 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.570 4.057 1.250" size="1.470 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.600 9.242 1.250" size="0.719 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.749 9.242 1.250" size="1.291 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.884 6.650 1.250" size="0.003 2.596 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.037 4.924 1.250" size="0.003 0.870 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.037 8.090 1.250" size="0.003 1.156 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="19.147 6.650 0.001" size="3.057 2.646 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.147 6.650 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.574 4.057 1.250" size="1.434 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.151 4.057 1.250" size="1.003 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.984 9.242 1.250" size="1.844 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.561 9.242 1.250" size="0.593 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.143 4.924 1.250" size="0.003 0.870 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.143 8.090 1.250" size="0.003 1.156 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="22.151 6.650 1.250" size="0.003 2.596 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="11.102 10.278 0.001" size="11.102 0.983 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.102 10.278 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.941 9.348 1.250" size="0.891 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.287 9.348 1.250" size="2.316 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.531 9.348 1.250" size="1.788 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.643 9.348 1.250" size="3.185 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.561 9.348 1.250" size="0.593 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="1.028 11.208 1.250" size="0.978 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.333 11.208 1.250" size="1.187 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.421 11.208 1.250" size="1.761 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="13.794 11.208 1.250" size="2.473 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="18.509 11.208 1.250" size="1.102 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.453 11.208 1.250" size="0.702 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.278 1.250" size="0.003 0.933 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="22.151 10.278 1.250" size="0.003 0.933 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.462 13.785 0.001" size="2.462 2.525 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.462 13.785 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.028 11.314 1.250" size="0.978 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.010 11.314 1.250" size="0.864 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="1.174 16.257 1.250" size="1.124 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.156 16.257 1.250" size="0.718 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.871 12.529 1.250" size="0.003 1.218 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.871 15.574 1.250" size="0.003 0.687 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="7.000 13.785 0.001" size="2.075 2.525 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.000 13.785 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.247 11.314 1.250" size="0.273 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="7.842 11.314 1.250" size="1.182 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.746 16.257 1.250" size="0.771 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.341 16.257 1.250" size="0.684 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.977 12.529 1.250" size="0.003 1.218 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.977 15.574 1.250" size="0.003 0.687 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.022 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="11.036 13.785 0.001" size="1.961 2.525 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.036 13.785 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.653 11.314 1.250" size="0.528 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.134 11.314 1.250" size="0.812 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.036 16.257 1.250" size="1.911 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.128 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.943 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.134 11.331 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.134 11.331 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="11.036 16.240 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.036 16.240 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="15.581 13.785 0.001" size="2.585 2.525 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.581 13.785 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.657 11.314 1.250" size="1.610 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.761 11.314 1.250" size="0.354 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.826 16.257 1.250" size="0.780 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.931 16.257 1.250" size="1.185 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.049 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="18.113 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="20.185 13.785 0.001" size="2.019 2.525 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.185 13.785 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="18.914 11.314 1.250" size="0.698 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.453 11.314 1.250" size="0.702 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.821 16.257 1.250" size="0.605 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.361 16.257 1.250" size="0.794 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.219 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="22.151 13.785 1.250" size="0.003 2.475 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="2.639 18.699 0.001" size="2.639 2.389 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.639 18.699 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.174 16.363 1.250" size="1.124 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.333 16.363 1.250" size="0.895 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="2.639 21.035 1.250" size="2.589 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 18.699 1.250" size="0.003 2.339 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.225 16.585 1.250" size="0.003 0.224 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.225 19.493 1.250" size="0.003 1.544 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 18.699 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 18.699 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="1.174 16.380 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.174 16.380 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="8.179 18.699 0.001" size="2.901 2.389 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.179 18.699 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.923 16.363 1.250" size="0.595 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.343 16.363 1.250" size="1.686 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.179 21.035 1.250" size="2.851 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.331 16.585 1.250" size="0.003 0.224 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.331 19.493 1.250" size="0.003 1.544 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.027 17.599 1.250" size="0.003 1.239 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.027 20.508 1.250" size="0.003 0.530 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="13.757 18.699 0.001" size="2.678 2.389 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.757 18.699 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.868 16.363 1.250" size="1.738 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.065 16.363 1.250" size="0.320 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.757 21.035 1.250" size="2.628 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.133 17.599 1.250" size="0.003 1.239 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.133 20.508 1.250" size="0.003 0.530 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.382 16.925 1.250" size="0.003 0.565 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.382 19.834 1.250" size="0.003 1.204 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="19.320 18.699 0.001" size="2.885 2.389 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.320 18.699 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.956 16.363 1.250" size="1.471 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="21.361 16.363 1.250" size="0.794 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="19.320 21.035 1.250" size="2.835 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="16.488 16.925 1.250" size="0.003 0.565 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="16.488 19.834 1.250" size="0.003 1.204 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="22.151 18.699 1.250" size="0.003 2.339 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="0.850 1.793 0.300" size="0.750 1.000 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.900 1.793 0.220" size="0.700 1.000 0.220" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.140 1.793 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="0.400 1.793 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="3.935 0.916 0.300" size="0.225 0.250 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="3.935 0.916 0.300" size="0.225 0.250 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="3.960 2.655 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.960 2.655 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.960 2.655 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.960 2.655 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="4.610 2.285 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="4.610 2.285 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="4.870 2.285 0.300" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="4.870 2.285 0.600" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="4.870 2.285 0.900" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="4.818 0.325 0.300" size="0.250 0.225 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="4.818 0.325 0.300" size="0.250 0.225 0.300" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="9.629 0.300 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.629 0.300 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.629 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.629 0.300 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="9.716 2.468 0.400" size="0.425 0.950 0.400" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.766 2.468 0.210" size="0.375 0.950 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="9.391 2.468 0.400" size="0.100 0.950 0.400" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="9.766 1.598 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="9.766 3.338 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="14.985 3.454 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="14.985 3.404 0.210" size="0.450 0.400 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="14.985 3.804 0.450" size="0.450 0.100 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="14.615 3.404 0.300" size="0.080 0.400 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="15.355 3.404 0.300" size="0.080 0.400 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="16.695 0.325 0.300" size="0.800 0.225 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="16.695 0.325 0.300" size="0.800 0.225 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="18.841 0.550 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="18.841 0.600 0.210" size="0.450 0.400 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="18.841 0.200 0.450" size="0.450 0.100 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="19.211 0.600 0.300" size="0.080 0.400 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="18.471 0.600 0.300" size="0.080 0.400 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="cylinder" pos="21.904 1.925 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.904 1.925 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.904 1.925 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.904 1.925 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="0.400 4.897 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 4.897 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 4.897 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 4.897 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="5.315 7.060 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.315 7.060 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.315 7.060 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.315 7.060 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="4.698 4.454 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.698 4.454 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.698 4.454 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.698 4.454 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="10.506 8.169 0.250" size="0.225 0.700 0.250" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="10.506 8.169 0.250" size="0.225 0.700 0.250" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="6.015 5.620 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.015 5.620 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.015 5.620 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.015 5.620 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="10.531 4.818 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="10.531 4.818 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="10.321 4.818 0.380" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="10.321 4.818 0.760" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="10.321 4.818 1.140" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="10.321 4.818 1.520" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="6.115 8.403 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.115 8.403 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.115 8.403 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.115 8.403 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="11.281 5.722 0.900" size="0.350 0.400 0.900" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="11.281 5.722 0.900" size="0.350 0.400 0.900" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="11.641 5.722 0.900" size="0.012 0.380 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="14.857 8.970 0.250" size="0.700 0.225 0.250" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="14.857 8.970 0.250" size="0.700 0.225 0.250" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="17.633 8.745 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="17.633 8.695 0.210" size="0.450 0.400 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="17.633 9.095 0.450" size="0.450 0.100 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="17.263 8.695 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="18.003 8.695 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="box" pos="18.097 4.329 0.300" size="0.250 0.225 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="18.097 4.329 0.300" size="0.250 0.225 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="21.854 6.338 0.600" size="0.250 0.500 0.600" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="21.854 6.338 0.600" size="0.250 0.500 0.600" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="21.594 6.338 0.300" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="21.594 6.338 0.600" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="21.594 6.338 0.900" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="cylinder" pos="21.929 10.733 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.929 10.733 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="18.242 9.695 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.242 9.695 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="18.242 9.695 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.242 9.695 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="4.524 12.433 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.524 12.433 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.524 12.433 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.524 12.433 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="0.425 13.302 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.425 13.302 0.450" size="0.325 0.325 0.450" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="8.725 13.647 0.600" size="0.250 0.500 0.600" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="8.725 13.647 0.600" size="0.250 0.500 0.600" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="8.465 13.647 0.300" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="8.465 13.647 0.600" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="8.465 13.647 0.900" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="box" pos="12.446 13.021 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="12.396 13.021 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="12.796 13.021 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="12.396 13.391 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="12.396 12.651 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="box" pos="11.957 15.910 0.375" size="0.600 0.300 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="11.957 15.910 0.725" size="0.600 0.300 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="11.377 15.910 0.350" size="0.020 0.270 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="12.537 15.910 0.350" size="0.020 0.270 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="cylinder" pos="13.396 15.107 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.396 15.107 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.396 15.107 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.396 15.107 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="17.500 15.760 0.450" size="0.450 0.450 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="17.500 15.710 0.210" size="0.450 0.400 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="17.500 16.110 0.450" size="0.450 0.100 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="17.130 15.710 0.300" size="0.080 0.400 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="17.870 15.710 0.300" size="0.080 0.400 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="13.396 12.387 1.000" size="0.300 0.700 1.000" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="13.396 12.387 1.000" size="0.300 0.700 1.000" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="18.466 12.663 0.950" size="0.200 0.600 0.950" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="18.466 12.663 0.950" size="0.200 0.600 0.950" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.676 12.663 0.380" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="18.676 12.663 0.760" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="18.676 12.663 1.140" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="18.676 12.663 1.520" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="box" pos="21.879 13.559 0.300" size="0.225 0.800 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="21.879 13.559 0.300" size="0.225 0.800 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="box" pos="4.853 20.156 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="4.853 20.156 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="1.481 20.738 0.500" size="0.500 0.250 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="1.481 20.738 0.500" size="0.500 0.250 0.500" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="1.481 20.478 0.500" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="cylinder" pos="0.275 18.974 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 18.974 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="cylinder" pos="5.578 19.465 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.578 19.465 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.578 19.465 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.578 19.465 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="box" pos="10.680 17.413 1.000" size="0.300 0.700 1.000" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="10.680 17.413 1.000" size="0.300 0.700 1.000" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="box" pos="11.992 16.635 0.250" size="0.700 0.225 0.250" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="11.992 16.635 0.250" size="0.700 0.225 0.250" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="cylinder" pos="15.725 20.638 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.725 20.638 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.725 20.638 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.725 20.638 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="box" pos="13.872 20.663 0.450" size="0.325 0.325 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="13.872 20.663 0.450" size="0.325 0.325 0.450" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="cylinder" pos="21.904 17.315 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.904 17.315 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.904 17.315 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.904 17.315 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_090">
      <geom class="col" group="3" name="lm_090" type="box" pos="21.804 19.775 0.375" size="0.300 0.600 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="21.804 19.775 0.725" size="0.300 0.600 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="21.804 20.355 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="21.804 19.195 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_091">
      <geom class="col" group="3" name="lm_091" type="cylinder" pos="18.938 20.688 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.938 20.688 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="18.938 20.688 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.938 20.688 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_092">
      <geom class="col" group="3" name="lm_092" type="cylinder" pos="16.735 19.582 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.735 19.582 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.735 19.582 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.735 19.582 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
