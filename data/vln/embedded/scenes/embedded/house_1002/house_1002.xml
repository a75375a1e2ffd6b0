<mujoco model="house_1002">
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
    <light name="sun" pos="11.789 10.696 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="11.789 10.696 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="11.789 10.696 2.520" size="11.889 10.796 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="11.789 0.000 1.250" size="11.839 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="11.789 21.392 1.250" size="11.839 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 10.696 1.250" size="0.050 10.746 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="23.577 10.696 1.250" size="0.050 10.746 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.394 4.749 1.250" size="0.444 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="3.552 4.749 1.250" size="1.813 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="7.769 4.749 1.250" size="1.504 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="12.032 4.749 1.250" size="1.859 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="15.802 4.749 1.250" size="1.010 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_5" type="box" pos="19.543 4.749 1.250" size="1.831 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_6" type="box" pos="22.951 4.749 1.250" size="0.676 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.963 9.604 1.250" size="1.013 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.676 9.604 1.250" size="1.801 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.243 9.604 1.250" size="1.866 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="13.949 9.604 1.250" size="1.940 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="19.052 9.604 1.250" size="2.263 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="22.921 9.604 1.250" size="0.706 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.047 11.473 1.250" size="1.097 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.536 11.473 1.250" size="1.493 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="8.881 11.473 1.250" size="1.952 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="13.703 11.473 1.250" size="1.970 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="18.748 11.473 1.250" size="2.175 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="22.725 11.473 1.250" size="0.902 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="0.503 16.762 1.250" size="0.553 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="4.633 16.762 1.250" size="2.677 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="11.920 16.762 1.250" size="3.709 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="18.358 16.762 1.250" size="1.829 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="22.357 16.762 1.250" size="1.270 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.102 1.446 1.250" size="0.050 1.496 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="4.102 4.321 1.250" size="0.050 0.478 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="7.488 2.374 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="11.594 2.374 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="15.627 2.374 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_5_0" type="box" pos="19.593 2.374 1.250" size="0.050 2.424 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="4.620 5.151 1.250" size="0.050 0.453 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_1" type="box" pos="4.620 8.079 1.250" size="0.050 1.575 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="8.287 7.176 1.250" size="0.050 2.477 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="13.249 7.176 1.250" size="0.050 2.477 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_0" type="box" pos="18.323 7.176 1.250" size="0.050 2.477 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.454 14.118 1.250" size="0.050 2.694 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="8.930 14.118 1.250" size="0.050 2.694 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="13.811 14.118 1.250" size="0.050 2.694 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="18.299 14.118 1.250" size="0.050 2.694 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="5.530 19.077 1.250" size="0.050 2.365 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="11.148 18.234 1.250" size="0.050 1.522 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="11.148 21.049 1.250" size="0.050 0.393 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="18.474 19.077 1.250" size="0.050 2.365 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.896 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.956 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.426 9.604 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.397 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.457 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.927 9.604 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.029 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.089 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.559 9.604 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.808 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.868 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.338 9.604 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.235 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="22.295 9.604 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.765 9.604 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.063 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.123 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.593 11.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.949 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.009 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.479 11.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.753 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.813 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.283 11.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.593 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.653 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.123 11.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.843 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.903 11.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.373 11.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.976 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.036 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.506 16.762 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.231 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.291 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.761 16.762 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.549 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.609 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.079 16.762 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.108 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.168 16.762 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.638 16.762 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="0.759 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.819 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.289 4.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.285 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.345 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.815 4.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.194 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.254 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.724 4.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.811 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.871 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.341 4.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.732 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.792 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.262 4.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.294 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="22.354 4.749 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.824 4.749 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.102 2.862 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.102 3.922 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.102 3.392 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.620 5.524 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.620 6.584 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.620 6.054 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.148 19.675 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.148 20.735 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.148 20.205 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.051 2.374 0.001" size="2.051 2.374 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.051 2.374 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.051 0.053 1.250" size="2.001 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.384 4.696 1.250" size="0.334 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="2.955 4.696 1.250" size="1.096 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.049 1.436 1.250" size="0.003 1.386 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.049 4.331 1.250" size="0.003 0.368 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="5.795 2.374 0.001" size="1.693 2.374 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.795 2.374 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.795 0.053 1.250" size="1.643 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.698 4.696 1.250" size="0.547 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="6.912 4.696 1.250" size="0.526 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.155 1.436 1.250" size="0.003 1.386 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.155 4.331 1.250" size="0.003 0.368 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.435 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="9.541 2.374 0.001" size="2.053 2.374 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.541 2.374 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.541 0.053 1.250" size="2.003 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.346 4.696 1.250" size="0.808 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.919 4.696 1.250" size="0.625 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="7.541 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.541 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="13.610 2.374 0.001" size="2.017 2.374 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.610 2.374 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.610 0.053 1.250" size="1.967 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.707 4.696 1.250" size="1.064 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.244 4.696 1.250" size="0.333 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="11.647 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.574 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="17.610 2.374 0.001" size="1.983 2.374 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="17.610 2.374 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.610 0.053 1.250" size="1.933 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.184 4.696 1.250" size="0.508 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.688 4.696 1.250" size="0.856 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.680 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.540 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="21.585 2.374 0.001" size="1.992 2.374 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.585 2.374 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="21.585 0.053 1.250" size="1.942 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.449 4.696 1.250" size="0.805 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="22.961 4.696 1.250" size="0.566 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.646 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="23.524 2.374 1.250" size="0.003 2.324 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="20.449 4.679 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="20.449 4.679 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="19.663 2.374 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="19.663 2.374 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="2.310 7.176 0.001" size="2.310 2.427 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.310 7.176 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.384 4.802 1.250" size="0.334 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.214 4.802 1.250" size="1.355 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.953 9.551 1.250" size="0.903 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.783 9.551 1.250" size="0.787 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.567 5.141 1.250" size="0.003 0.343 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.567 8.089 1.250" size="0.003 1.465 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="6.454 7.176 0.001" size="1.834 2.427 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.454 7.176 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.958 4.802 1.250" size="0.288 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.311 4.802 1.250" size="0.926 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.513 9.551 1.250" size="0.843 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.867 9.551 1.250" size="0.370 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.673 5.141 1.250" size="0.003 0.343 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.673 8.089 1.250" size="0.003 1.465 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.234 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.217 7.176 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.217 7.176 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="7.311 4.819 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.311 4.819 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="10.768 7.176 0.001" size="2.481 2.427 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.768 7.176 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.745 4.802 1.250" size="0.408 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.746 4.802 1.250" size="1.453 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="9.663 9.551 1.250" size="1.326 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="12.664 9.551 1.250" size="0.535 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.340 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="13.196 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="15.786 7.176 0.001" size="2.537 2.427 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.786 7.176 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.535 4.802 1.250" size="0.236 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.802 4.802 1.250" size="0.890 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="18.053 4.802 1.250" size="0.221 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.534 9.551 1.250" size="1.234 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="17.591 9.551 1.250" size="0.683 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.302 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="18.270 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.802 4.819 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.802 4.819 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
      <geom class="vis" group="1" type="box" pos="13.319 7.176 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.319 7.176 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="20.950 7.176 0.001" size="2.627 2.427 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.950 7.176 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.814 4.802 1.250" size="1.440 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.961 4.802 1.250" size="0.566 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.784 9.551 1.250" size="1.411 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.931 9.551 1.250" size="0.596 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.376 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="23.524 7.176 1.250" size="0.003 2.377 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="23.507 7.176 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="23.507 7.176 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="11.789 10.538 0.001" size="11.789 0.935 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.789 10.538 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.953 9.657 1.250" size="0.903 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.676 9.657 1.250" size="1.681 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.243 9.657 1.250" size="1.746 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.949 9.657 1.250" size="1.820 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="19.052 9.657 1.250" size="2.143 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="22.931 9.657 1.250" size="0.596 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="1.037 11.420 1.250" size="0.987 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.536 11.420 1.250" size="1.373 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.881 11.420 1.250" size="1.832 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.703 11.420 1.250" size="1.850 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="18.748 11.420 1.250" size="2.055 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="22.735 11.420 1.250" size="0.792 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 10.538 1.250" size="0.003 0.885 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="23.524 10.538 1.250" size="0.003 0.885 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="2.227 14.118 0.001" size="2.227 2.644 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.227 14.118 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.037 11.526 1.250" size="0.987 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.784 11.526 1.250" size="0.621 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.493 16.709 1.250" size="0.443 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.240 16.709 1.250" size="1.164 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.401 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.384 14.118 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.384 14.118 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="6.692 14.118 0.001" size="2.238 2.644 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.692 14.118 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.207 11.526 1.250" size="0.702 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.964 11.526 1.250" size="0.915 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="5.848 16.709 1.250" size="1.343 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.605 16.709 1.250" size="0.274 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.507 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.877 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="11.370 14.118 0.001" size="2.441 2.644 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.370 14.118 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.846 11.526 1.250" size="0.866 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.807 11.526 1.250" size="0.954 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="11.370 16.709 1.250" size="2.391 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="8.983 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="13.758 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="16.055 14.118 0.001" size="2.244 2.644 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.055 14.118 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.707 11.526 1.250" size="0.846 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="17.471 11.526 1.250" size="0.778 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.685 16.709 1.250" size="0.824 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="17.449 16.709 1.250" size="0.800 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.864 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.246 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.685 16.692 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.685 16.692 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="13.881 14.118 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.881 14.118 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="20.938 14.118 0.001" size="2.639 2.644 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.938 14.118 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.576 11.526 1.250" size="1.227 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="22.735 11.526 1.250" size="0.792 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="19.208 16.709 1.250" size="0.859 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="22.367 16.709 1.250" size="1.160 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.352 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="23.524 14.118 1.250" size="0.003 2.594 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="2.765 19.077 0.001" size="2.765 2.315 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.765 19.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.493 16.815 1.250" size="0.443 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.778 16.815 1.250" size="1.702 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="2.765 21.339 1.250" size="2.715 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 19.077 1.250" size="0.003 2.265 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="5.477 19.077 1.250" size="0.003 2.265 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 19.077 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 19.077 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="8.339 19.077 0.001" size="2.809 2.315 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.339 19.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.386 16.815 1.250" size="0.805 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.715 16.815 1.250" size="1.384 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.339 21.339 1.250" size="2.759 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.583 19.077 1.250" size="0.003 2.265 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.095 18.224 1.250" size="0.003 1.412 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.095 21.059 1.250" size="0.003 0.283 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.078 18.224 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.078 18.224 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_19">
      <geom class="vis" group="2" name="floor_room_19" type="box" pos="14.811 19.077 0.001" size="3.663 2.315 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.811 19.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.354 16.815 1.250" size="2.155 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="17.536 16.815 1.250" size="0.887 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.811 21.339 1.250" size="3.613 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.201 18.224 1.250" size="0.003 1.412 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.201 21.059 1.250" size="0.003 0.283 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.421 19.077 1.250" size="0.003 2.265 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.218 18.224 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.218 18.224 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_20">
      <geom class="vis" group="2" name="floor_room_20" type="box" pos="21.025 19.077 0.001" size="2.552 2.315 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.025 19.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.296 16.815 1.250" size="0.772 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="22.367 16.815 1.250" size="1.160 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.025 21.339 1.250" size="2.502 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="18.527 19.077 1.250" size="0.003 2.265 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="23.524 19.077 1.250" size="0.003 2.265 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="0.550 2.315 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="0.600 2.315 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="0.200 2.315 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 1.945 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 2.685 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="3.802 0.690 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.802 0.690 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.802 0.690 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.802 0.690 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="0.300 0.670 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 0.670 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 0.670 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 0.670 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="5.954 0.425 0.450" size="0.350 0.325 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="5.954 0.425 0.450" size="0.350 0.325 0.450" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="7.088 2.885 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.088 2.885 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="7.088 2.885 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.088 2.885 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="4.527 0.920 0.450" size="0.325 0.350 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="4.527 0.920 0.450" size="0.325 0.350 0.450" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="9.946 0.350 0.500" size="0.500 0.250 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="9.946 0.350 0.500" size="0.500 0.250 0.500" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="9.946 0.610 0.500" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="7.938 2.913 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.938 2.913 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.938 2.913 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.938 2.913 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="13.162 0.425 0.450" size="0.325 0.325 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="13.162 0.425 0.450" size="0.325 0.325 0.450" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="12.019 3.649 0.450" size="0.325 0.325 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="12.019 3.649 0.450" size="0.325 0.325 0.450" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="15.302 1.198 0.250" size="0.225 0.700 0.250" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="15.302 1.198 0.250" size="0.225 0.700 0.250" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="16.283 0.450 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.283 0.450 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.283 0.450 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.283 0.450 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="16.077 1.860 0.450" size="0.350 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.077 1.860 0.450" size="0.350 0.450" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.077 1.860 0.150" size="0.360 0.025" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.077 1.860 0.750" size="0.360 0.025" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="19.042 4.324 0.450" size="0.325 0.325 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="19.042 4.324 0.450" size="0.325 0.325 0.450" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="20.487 0.300 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="20.487 0.300 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.487 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="20.487 0.300 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="cylinder" pos="23.277 3.343 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="23.277 3.343 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="23.277 3.343 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="23.277 3.343 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="23.227 1.846 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="23.227 1.846 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="22.967 1.846 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="22.967 1.846 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="22.967 1.846 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="0.300 7.887 0.950" size="0.200 0.600 0.950" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="0.300 7.887 0.950" size="0.200 0.600 0.950" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 7.887 0.380" size="0.012 0.570 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 7.887 0.760" size="0.012 0.570 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 7.887 1.140" size="0.012 0.570 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="0.510 7.887 1.520" size="0.012 0.570 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="4.095 8.393 0.400" size="0.425 0.950 0.400" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="4.045 8.393 0.210" size="0.375 0.950 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="4.420 8.393 0.400" size="0.100 0.950 0.400" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="4.045 9.263 0.300" size="0.375 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="4.045 7.523 0.300" size="0.375 0.080 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="7.737 5.681 0.450" size="0.450 0.450 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="7.687 5.681 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="8.087 5.681 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="7.687 6.051 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="7.687 5.311 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="5.020 7.951 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.020 7.951 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.020 7.951 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.020 7.951 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="12.749 7.157 0.375" size="0.400 0.650 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="12.749 7.157 0.725" size="0.400 0.650 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="13.089 7.747 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="12.409 7.747 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="13.089 6.567 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="12.409 6.567 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="9.596 9.254 0.500" size="0.500 0.250 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="9.596 9.254 0.500" size="0.500 0.250 0.500" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="9.596 8.994 0.500" size="0.475 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="13.549 6.226 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.549 6.226 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.549 6.226 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.549 6.226 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="box" pos="13.599 7.743 0.600" size="0.250 0.500 0.600" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="13.599 7.743 0.600" size="0.250 0.500 0.600" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="13.859 7.743 0.300" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="13.859 7.743 0.600" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="13.859 7.743 0.900" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="19.774 9.204 1.000" size="0.700 0.300 1.000" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="19.774 9.204 1.000" size="0.700 0.300 1.000" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="cylinder" pos="23.302 5.781 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="23.302 5.781 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="box" pos="23.027 7.389 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="22.977 7.389 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="23.377 7.389 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="22.977 7.759 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="22.977 7.019 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="0.275 10.318 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 10.318 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="cylinder" pos="23.302 10.164 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="23.302 10.164 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="0.755 11.773 0.950" size="0.600 0.200 0.950" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="0.755 11.773 0.950" size="0.600 0.200 0.950" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="0.755 11.983 0.380" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="0.755 11.983 0.760" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="0.755 11.983 1.140" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="0.755 11.983 1.520" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="3.954 14.483 0.375" size="0.400 0.650 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="3.954 14.483 0.725" size="0.400 0.650 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="4.294 15.073 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="3.614 15.073 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="4.294 13.893 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="3.614 13.893 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="cylinder" pos="0.275 13.899 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 13.899 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="box" pos="5.304 15.367 0.300" size="0.750 1.000 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.354 15.367 0.220" size="0.700 1.000 0.220" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="4.594 15.367 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="4.854 15.367 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="box" pos="4.854 12.447 0.375" size="0.300 0.600 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="4.854 12.447 0.725" size="0.300 0.600 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="4.854 11.867 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="4.854 13.027 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="13.311 15.638 0.375" size="0.400 0.650 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="13.311 15.638 0.725" size="0.400 0.650 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="13.651 16.228 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="12.971 16.228 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="13.651 15.048 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="12.971 15.048 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="cylinder" pos="13.511 12.865 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.511 12.865 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.511 12.865 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.511 12.865 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="box" pos="11.472 16.462 0.950" size="0.600 0.200 0.950" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="11.472 16.462 0.950" size="0.600 0.200 0.950" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="11.472 16.252 0.380" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="11.472 16.252 0.760" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="11.472 16.252 1.140" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="11.472 16.252 1.520" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="box" pos="14.136 12.545 0.300" size="0.225 0.800 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="14.136 12.545 0.300" size="0.225 0.800 0.300" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="box" pos="17.749 13.413 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="17.699 13.413 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="18.099 13.413 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="17.699 13.783 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="17.699 13.043 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="box" pos="23.177 13.721 0.375" size="0.300 0.600 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="23.177 13.721 0.725" size="0.300 0.600 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="23.177 14.301 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="23.177 13.141 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="box" pos="18.699 15.067 1.000" size="0.300 0.700 1.000" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="18.699 15.067 1.000" size="0.300 0.700 1.000" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="box" pos="22.749 16.212 0.450" size="0.450 0.450 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="22.749 16.162 0.210" size="0.450 0.400 0.210" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="22.749 16.562 0.450" size="0.450 0.100 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="22.379 16.162 0.300" size="0.080 0.400 0.300" rgba="0.784 0.400 0.040 1"/>
      <geom class="vis" group="1" type="box" pos="23.119 16.162 0.300" size="0.080 0.400 0.300" rgba="0.784 0.400 0.040 1"/>
    </body>
    <body name="lm_090">
      <geom class="col" group="3" name="lm_090" type="cylinder" pos="3.296 20.942 0.450" size="0.350 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.296 20.942 0.450" size="0.350 0.450" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.296 20.942 0.150" size="0.360 0.025" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.296 20.942 0.750" size="0.360 0.025" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_091">
      <geom class="col" group="3" name="lm_091" type="box" pos="5.105 20.666 0.450" size="0.325 0.325 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="5.105 20.666 0.450" size="0.325 0.325 0.450" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_092">
      <geom class="col" group="3" name="lm_092" type="box" pos="0.425 20.355 0.450" size="0.325 0.325 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.425 20.355 0.450" size="0.325 0.325 0.450" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_093">
      <geom class="col" group="3" name="lm_093" type="box" pos="1.779 20.967 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="1.779 20.967 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_094">
      <geom class="col" group="3" name="lm_094" type="box" pos="6.055 19.892 0.400" size="0.425 0.950 0.400" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="6.105 19.892 0.210" size="0.375 0.950 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="5.730 19.892 0.400" size="0.100 0.950 0.400" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="6.105 19.022 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="6.105 20.762 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_095">
      <geom class="col" group="3" name="lm_095" type="box" pos="10.748 17.944 0.375" size="0.300 0.600 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="10.748 17.944 0.725" size="0.300 0.600 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="10.748 18.524 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="10.748 17.364 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_096">
      <geom class="col" group="3" name="lm_096" type="box" pos="8.690 20.842 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="8.690 20.792 0.210" size="0.450 0.400 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="8.690 21.192 0.450" size="0.450 0.100 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="8.320 20.792 0.300" size="0.080 0.400 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="9.060 20.792 0.300" size="0.080 0.400 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_097">
      <geom class="col" group="3" name="lm_097" type="box" pos="15.580 20.867 0.400" size="0.950 0.425 0.400" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="15.580 20.817 0.210" size="0.950 0.375 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="15.580 21.192 0.400" size="0.950 0.100 0.400" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="14.710 20.817 0.300" size="0.080 0.375 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="16.450 20.817 0.300" size="0.080 0.375 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_098">
      <geom class="col" group="3" name="lm_098" type="box" pos="11.548 17.606 0.375" size="0.300 0.600 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="11.548 17.606 0.725" size="0.300 0.600 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="11.548 17.026 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="11.548 18.186 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_099">
      <geom class="col" group="3" name="lm_099" type="cylinder" pos="18.074 18.940 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.074 18.940 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="18.074 18.940 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.074 18.940 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_100">
      <geom class="col" group="3" name="lm_100" type="box" pos="18.824 18.719 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="18.824 18.719 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="19.084 18.719 0.500" size="0.012 0.475 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_101">
      <geom class="col" group="3" name="lm_101" type="box" pos="23.227 18.597 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="23.227 18.597 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="22.967 18.597 0.500" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_102">
      <geom class="col" group="3" name="lm_102" type="box" pos="19.204 21.042 0.500" size="0.500 0.250 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="19.204 21.042 0.500" size="0.500 0.250 0.500" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="19.204 20.782 0.500" size="0.475 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
