<mujoco model="house_1003">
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
    <light name="sun" pos="11.518 9.827 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="11.518 9.827 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="11.518 9.827 2.520" size="11.618 9.927 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="11.518 0.000 1.250" size="11.568 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="11.518 19.653 1.250" size="11.568 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 9.827 1.250" size="0.050 9.877 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="23.036 9.827 1.250" size="0.050 9.877 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.432 4.525 1.250" size="0.482 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.966 4.525 1.250" size="3.151 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="10.902 4.525 1.250" size="1.886 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="15.504 4.525 1.250" size="1.816 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="20.653 4.525 1.250" size="2.433 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.908 9.503 1.250" size="0.958 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.741 9.503 1.250" size="1.976 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.496 9.503 1.250" size="1.879 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="14.825 9.503 1.250" size="2.549 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="19.685 9.503 1.250" size="1.411 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="22.541 9.503 1.250" size="0.545 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.044 11.620 1.250" size="1.094 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.687 11.620 1.250" size="1.650 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.091 11.620 1.250" size="1.854 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="14.021 11.620 1.250" size="2.175 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="18.670 11.620 1.250" size="1.574 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="22.115 11.620 1.250" size="0.971 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="1.723 15.651 1.250" size="1.773 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="6.235 15.651 1.250" size="1.839 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="11.819 15.651 1.250" size="2.845 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="16.406 15.651 1.250" size="0.843 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="20.617 15.651 1.250" size="2.468 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="6.298 1.427 1.250" size="0.050 1.477 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="6.298 4.189 1.250" size="0.050 0.385 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="11.438 2.262 1.250" size="0.050 2.312 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="16.668 1.470 1.250" size="0.050 1.520 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="16.668 4.233 1.250" size="0.050 0.342 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="4.698 7.014 1.250" size="0.050 2.539 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="9.849 7.014 1.250" size="0.050 2.539 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="14.362 7.014 1.250" size="0.050 2.539 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_0" type="box" pos="19.051 6.112 1.250" size="0.050 1.637 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_1" type="box" pos="19.051 9.101 1.250" size="0.050 0.452 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.040 13.636 1.250" size="0.050 2.066 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="10.077 13.636 1.250" size="0.050 2.066 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="13.777 12.660 1.250" size="0.050 1.090 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_1" type="box" pos="13.777 15.175 1.250" size="0.050 0.526 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="19.066 13.636 1.250" size="0.050 2.066 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="5.698 17.652 1.250" size="0.050 2.051 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="11.057 16.018 1.250" size="0.050 0.417 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="11.057 18.519 1.250" size="0.050 1.184 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="16.477 17.652 1.250" size="0.050 2.051 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.785 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.845 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.315 9.503 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.638 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.698 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.168 9.503 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.295 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.355 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.825 9.503 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.294 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.354 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.824 9.503 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.016 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="22.076 9.503 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.546 9.503 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.057 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.117 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.587 11.620 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.257 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.317 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.787 11.620 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.865 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.925 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.395 11.620 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.116 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.176 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.646 11.620 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.163 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.223 11.620 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.693 11.620 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.416 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.476 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.946 15.651 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.994 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.054 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.524 15.651 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.583 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.643 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.113 15.651 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.169 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.229 15.651 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.699 15.651 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.834 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.894 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.364 4.525 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.037 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.097 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.567 4.525 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.708 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.768 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.238 4.525 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.241 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.301 4.525 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.771 4.525 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.298 2.824 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.298 3.884 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.298 3.354 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.668 2.911 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.668 3.971 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.668 3.441 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.051 7.669 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.051 8.729 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.051 8.199 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.777 13.669 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.777 14.729 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.777 14.199 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.057 16.356 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.057 17.416 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.057 16.886 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="3.149 2.262 0.001" size="3.149 2.262 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="3.149 2.262 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="3.149 0.053 1.250" size="3.099 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.422 4.472 1.250" size="0.372 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.091 4.472 1.250" size="2.157 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.262 1.250" size="0.003 2.212 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.245 1.417 1.250" size="0.003 1.367 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.245 4.199 1.250" size="0.003 0.275 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.228 1.417 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.228 1.417 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="8.868 2.262 0.001" size="2.570 2.262 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.868 2.262 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.868 0.053 1.250" size="2.520 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="7.172 4.472 1.250" size="0.824 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="10.262 4.472 1.250" size="1.125 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="6.351 1.417 1.250" size="0.003 1.367 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="6.351 4.199 1.250" size="0.003 0.275 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.385 2.262 1.250" size="0.003 2.212 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.868 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.868 0.070 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="14.053 2.262 0.001" size="2.615 2.262 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.053 2.262 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.053 0.053 1.250" size="2.565 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.078 4.472 1.250" size="0.590 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.213 4.472 1.250" size="1.405 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.491 2.262 1.250" size="0.003 2.212 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.615 1.460 1.250" size="0.003 1.410 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.615 4.243 1.250" size="0.003 0.232 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="15.213 4.455 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.213 4.455 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="19.852 2.262 0.001" size="3.184 2.262 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.852 2.262 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.852 0.053 1.250" size="3.134 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.959 4.472 1.250" size="0.242 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.663 4.472 1.250" size="2.323 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.721 1.460 1.250" size="0.003 1.410 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.721 4.243 1.250" size="0.003 0.232 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="22.983 2.262 1.250" size="0.003 2.212 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.738 1.460 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.738 1.460 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="2.349 7.014 0.001" size="2.349 2.489 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.349 7.014 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.422 4.578 1.250" size="0.372 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="3.291 4.578 1.250" size="1.357 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.898 9.450 1.250" size="0.848 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="3.767 9.450 1.250" size="0.882 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.645 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="7.274 7.014 0.001" size="2.575 2.489 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.274 7.014 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.373 4.578 1.250" size="1.624 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.468 4.578 1.250" size="0.331 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.673 9.450 1.250" size="0.925 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.768 9.450 1.250" size="1.031 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.751 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.796 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="12.106 7.014 0.001" size="2.257 2.489 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.106 7.014 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.283 4.578 1.250" size="1.385 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.060 4.578 1.250" size="0.252 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="10.577 9.450 1.250" size="0.678 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="13.354 9.450 1.250" size="0.958 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.902 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.309 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.292 7.014 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.292 7.014 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="16.707 7.014 0.001" size="2.344 2.489 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.707 7.014 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.806 4.578 1.250" size="1.394 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.671 4.578 1.250" size="0.330 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.833 9.450 1.250" size="1.421 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.697 9.450 1.250" size="0.303 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.415 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.998 6.102 1.250" size="0.003 1.527 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.998 9.111 1.250" size="0.003 0.342 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.432 7.014 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.432 7.014 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="21.043 7.014 0.001" size="1.992 2.489 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.043 7.014 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="21.043 4.578 1.250" size="1.942 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.038 9.450 1.250" size="0.938 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.551 9.450 1.250" size="0.435 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.104 6.102 1.250" size="0.003 1.527 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.104 9.111 1.250" size="0.003 0.342 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.983 7.014 1.250" size="0.003 2.439 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.038 9.433 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.038 9.433 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="11.518 10.561 0.001" size="11.518 1.058 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.518 10.561 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.898 9.556 1.250" size="0.848 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.741 9.556 1.250" size="1.856 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.496 9.556 1.250" size="1.759 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.825 9.556 1.250" size="2.429 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="19.685 9.556 1.250" size="1.291 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="22.551 9.556 1.250" size="0.435 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="1.034 11.567 1.250" size="0.984 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.687 11.567 1.250" size="1.530 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="9.091 11.567 1.250" size="1.734 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.021 11.567 1.250" size="2.055 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="18.670 11.567 1.250" size="1.454 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="22.125 11.567 1.250" size="0.861 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.561 1.250" size="0.003 1.008 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="22.983 10.561 1.250" size="0.003 1.008 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.520 13.636 0.001" size="2.520 2.016 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.520 13.636 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.034 11.673 1.250" size="0.984 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.073 11.673 1.250" size="0.916 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="1.713 15.598 1.250" size="1.663 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.753 15.598 1.250" size="0.237 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.987 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="7.558 13.636 0.001" size="2.519 2.016 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.558 13.636 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.653 11.673 1.250" size="0.564 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.692 11.673 1.250" size="1.335 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="6.522 15.598 1.250" size="1.432 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.561 15.598 1.250" size="0.467 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.093 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.024 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="11.927 13.636 0.001" size="1.850 2.016 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.927 13.636 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.476 11.673 1.250" size="0.349 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.846 11.673 1.250" size="0.881 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.927 15.598 1.250" size="1.800 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.130 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.724 12.650 1.250" size="0.003 0.980 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.724 15.185 1.250" size="0.003 0.416 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.846 11.690 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.846 11.690 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="16.421 13.636 0.001" size="2.644 2.016 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.421 13.636 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.951 11.673 1.250" size="1.125 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.116 11.673 1.250" size="0.900 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.185 15.598 1.250" size="0.358 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.406 15.598 1.250" size="0.723 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.642 15.598 1.250" size="0.373 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.830 12.650 1.250" size="0.003 0.980 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.830 15.185 1.250" size="0.003 0.416 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.013 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="21.051 13.636 0.001" size="1.985 2.016 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.051 13.636 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.619 11.673 1.250" size="0.504 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="22.125 11.673 1.250" size="0.861 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="21.051 15.598 1.250" size="1.935 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="19.119 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="22.983 13.636 1.250" size="0.003 1.966 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="22.966 13.636 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="22.966 13.636 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="2.849 17.652 0.001" size="2.849 2.001 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.849 17.652 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.713 15.704 1.250" size="1.663 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="5.082 15.704 1.250" size="0.566 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="2.849 19.600 1.250" size="2.799 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 17.652 1.250" size="0.003 1.951 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="5.645 17.652 1.250" size="0.003 1.951 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="1.713 15.721 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.713 15.721 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="0.070 17.652 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 17.652 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="8.377 17.652 0.001" size="2.680 2.001 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.377 17.652 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.851 15.704 1.250" size="1.103 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.050 15.704 1.250" size="0.957 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.377 19.600 1.250" size="2.630 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.751 17.652 1.250" size="0.003 1.951 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.004 16.008 1.250" size="0.003 0.307 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.004 18.529 1.250" size="0.003 1.074 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.987 18.529 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.987 18.529 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="13.767 17.652 0.001" size="2.710 2.001 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.767 17.652 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.825 15.704 1.250" size="1.718 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.055 15.704 1.250" size="0.372 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.767 19.600 1.250" size="2.660 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.110 16.008 1.250" size="0.003 0.307 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.110 18.529 1.250" size="0.003 1.074 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.424 17.652 1.250" size="0.003 1.951 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="19.756 17.652 0.001" size="3.279 2.001 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.756 17.652 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.828 15.704 1.250" size="0.301 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="20.627 15.704 1.250" size="2.358 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="19.756 19.600 1.250" size="3.229 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.530 17.652 1.250" size="0.003 1.951 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="22.983 17.652 1.250" size="0.003 1.951 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="20.627 15.721 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.627 15.721 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="box" pos="0.801 0.500 0.375" size="0.650 0.400 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.801 0.500 0.725" size="0.650 0.400 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="1.391 0.160 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="1.391 0.840 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="0.211 0.160 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="0.211 0.840 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="3.012 0.500 0.375" size="0.650 0.400 0.375" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="3.012 0.500 0.725" size="0.650 0.400 0.025" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="3.602 0.160 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="3.602 0.840 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="2.422 0.160 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="2.422 0.840 0.350" size="0.030 0.030 0.350" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="cylinder" pos="0.300 3.106 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 3.106 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 3.106 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 3.106 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="10.888 1.992 0.450" size="0.450 0.450 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="10.838 1.992 0.210" size="0.400 0.450 0.210" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="11.238 1.992 0.450" size="0.100 0.450 0.450" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="10.838 2.362 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.838 1.622 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="7.373 0.325 0.300" size="0.250 0.225 0.300" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="7.373 0.325 0.300" size="0.250 0.225 0.300" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="10.052 4.225 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.052 4.225 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.052 4.225 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.052 4.225 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="15.320 0.400 1.000" size="0.700 0.300 1.000" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="15.320 0.400 1.000" size="0.700 0.300 1.000" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="13.306 0.400 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.306 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.306 0.400 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.306 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="22.536 1.075 0.375" size="0.400 0.650 0.375" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="22.536 1.075 0.725" size="0.400 0.650 0.025" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="22.876 1.665 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="22.196 1.665 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="22.876 0.485 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="22.196 0.485 0.350" size="0.030 0.030 0.350" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="17.093 1.889 0.450" size="0.325 0.350 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="17.093 1.889 0.450" size="0.325 0.350 0.450" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="17.836 0.350 0.500" size="0.500 0.250 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="17.836 0.350 0.500" size="0.500 0.250 0.500" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="17.836 0.610 0.500" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="4.273 5.472 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="4.273 5.472 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="4.298 8.939 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.298 8.939 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.298 8.939 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.298 8.939 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="5.098 5.473 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.098 5.473 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.098 5.473 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.098 5.473 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="4.998 6.688 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.998 6.688 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.998 6.688 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.998 6.688 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="9.524 7.493 0.250" size="0.225 0.700 0.250" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="9.524 7.493 0.250" size="0.225 0.700 0.250" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="4.973 8.279 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.973 8.279 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="10.174 6.039 0.250" size="0.225 0.700 0.250" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="10.174 6.039 0.250" size="0.225 0.700 0.250" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="cylinder" pos="13.962 6.028 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.962 6.028 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.962 6.028 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.962 6.028 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="14.912 6.575 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="14.962 6.575 0.210" size="0.400 0.450 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="14.562 6.575 0.450" size="0.100 0.450 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="14.962 6.205 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.962 6.945 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="cylinder" pos="14.662 8.444 0.850" size="0.200 0.850" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.662 8.444 0.020" size="0.140 0.020" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.662 8.444 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.662 8.444 1.550" size="0.200 0.150" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="19.351 5.416 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.351 5.416 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.351 5.416 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.351 5.416 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="box" pos="22.486 6.658 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="22.436 6.658 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="22.836 6.658 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="22.436 7.028 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="22.436 6.288 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="8.667 9.778 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.667 9.778 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="cylinder" pos="0.275 10.600 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 10.600 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="box" pos="4.690 13.427 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="4.690 13.427 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="4.430 13.427 0.500" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="0.275 13.834 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 13.834 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="9.752 13.454 0.300" size="0.225 0.250 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="9.752 13.454 0.300" size="0.225 0.250 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="9.752 12.065 0.300" size="0.225 0.250 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="9.752 12.065 0.300" size="0.225 0.250 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="cylinder" pos="5.340 12.882 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.340 12.882 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.340 12.882 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.340 12.882 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="10.377 13.879 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.377 13.879 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.377 13.879 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.377 13.879 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="box" pos="10.842 15.351 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="10.842 15.351 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="10.842 15.141 0.380" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="10.842 15.141 0.760" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="10.842 15.141 1.140" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="10.842 15.141 1.520" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="14.127 12.410 0.500" size="0.250 0.500 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="14.127 12.410 0.500" size="0.250 0.500 0.500" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="14.387 12.410 0.500" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="18.516 13.429 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="18.466 13.429 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="18.866 13.429 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="18.466 13.799 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="18.466 13.059 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="cylinder" pos="21.777 15.376 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.777 15.376 0.500" size="0.175 0.500" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="cylinder" pos="22.761 12.961 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="22.761 12.961 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="cylinder" pos="0.400 16.326 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 16.326 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 16.326 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 16.326 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="cylinder" pos="5.398 17.435 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.398 17.435 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.398 17.435 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.398 17.435 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="box" pos="6.123 16.998 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="6.123 16.998 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="cylinder" pos="9.256 19.253 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="9.256 19.253 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="9.256 19.253 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="9.256 19.253 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="box" pos="12.849 19.303 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="12.849 19.303 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="12.849 19.043 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="cylinder" pos="16.077 18.987 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.077 18.987 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="16.077 18.987 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.077 18.987 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="cylinder" pos="11.357 18.865 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.357 18.865 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.357 18.865 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.357 18.865 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="cylinder" pos="16.752 17.122 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.752 17.122 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="box" pos="20.141 16.076 0.450" size="0.325 0.325 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="20.141 16.076 0.450" size="0.325 0.325 0.450" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_090">
      <geom class="col" group="3" name="lm_090" type="cylinder" pos="19.745 19.378 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.745 19.378 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_091">
      <geom class="col" group="3" name="lm_091" type="cylinder" pos="22.636 16.933 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="22.636 16.933 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="22.636 16.933 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="22.636 16.933 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
