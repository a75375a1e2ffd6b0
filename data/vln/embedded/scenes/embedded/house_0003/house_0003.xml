<mujoco model="house_0003">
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
    <light name="sun" pos="10.582 7.800 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.582 7.800 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.582 7.800 2.520" size="10.682 7.900 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.582 0.000 1.250" size="10.632 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.582 15.600 1.250" size="10.632 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.800 1.250" size="0.050 7.850 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.165 7.800 1.250" size="0.050 7.850 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.889 5.106 1.250" size="0.939 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.784 5.106 1.250" size="2.056 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="8.899 5.106 1.250" size="1.159 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="11.932 5.106 1.250" size="0.973 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="15.864 5.106 1.250" size="2.059 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_5" type="box" pos="20.019 5.106 1.250" size="1.196 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.222 7.042 1.250" size="1.272 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.659 7.042 1.250" size="1.264 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="8.900 7.042 1.250" size="2.077 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="12.875 7.042 1.250" size="0.997 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="16.563 7.042 1.250" size="1.791 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="20.235 7.042 1.250" size="0.980 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.731 11.138 1.250" size="0.781 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.179 11.138 1.250" size="1.766 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="8.024 11.138 1.250" size="1.179 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="12.458 11.138 1.250" size="2.355 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="17.351 11.138 1.250" size="1.638 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="20.552 11.138 1.250" size="0.663 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="3.666 0.582 1.250" size="0.050 0.632 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="3.666 3.635 1.250" size="0.050 1.521 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="8.390 2.553 1.250" size="0.050 2.603 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="12.125 0.778 1.250" size="0.050 0.828 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="12.125 3.831 1.250" size="0.050 1.325 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="16.800 0.889 1.250" size="0.050 0.939 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_1" type="box" pos="16.800 3.943 1.250" size="0.050 1.214 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="4.959 7.921 1.250" size="0.050 0.929 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_1" type="box" pos="4.959 10.469 1.250" size="0.050 0.719 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="8.504 9.090 1.250" size="0.050 2.098 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="12.721 9.090 1.250" size="0.050 2.098 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_4_0" type="box" pos="17.017 8.230 1.250" size="0.050 1.238 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_4_1" type="box" pos="17.017 10.778 1.250" size="0.050 0.410 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="3.709 11.587 1.250" size="0.050 0.499 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_1" type="box" pos="3.709 14.318 1.250" size="0.050 1.332 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="7.633 13.369 1.250" size="0.050 2.281 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="12.282 13.369 1.250" size="0.050 2.281 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="16.920 11.986 1.250" size="0.050 0.897 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_1" type="box" pos="16.920 14.717 1.250" size="0.050 0.933 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.748 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.808 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.278 5.106 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.760 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.820 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.290 5.106 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.979 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.039 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.509 5.106 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.825 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.885 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.355 5.106 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.843 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.903 5.106 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.373 5.106 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.414 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.474 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.944 7.042 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.843 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.903 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.373 7.042 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.898 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.958 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.428 7.042 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.792 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.852 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.322 7.042 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.274 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.334 7.042 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.804 7.042 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.432 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.492 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.962 11.138 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.865 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.925 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.395 11.138 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.124 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.184 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.654 11.138 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.733 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.793 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.263 11.138 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.909 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.969 11.138 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.439 11.138 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.666 1.134 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.666 2.194 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.666 1.664 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.125 1.526 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.125 2.586 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.125 2.056 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.800 1.749 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.800 2.809 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.800 2.279 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.959 8.770 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.959 9.830 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.959 9.300 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.017 9.388 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.017 10.448 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.017 9.918 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.709 12.006 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.709 13.066 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.709 12.536 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.920 12.803 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.920 13.863 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.920 13.333 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="1.833 2.553 0.001" size="1.833 2.553 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.833 2.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.833 0.053 1.250" size="1.783 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.879 5.053 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.232 5.053 1.250" size="0.384 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.553 1.250" size="0.003 2.503 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.613 0.572 1.250" size="0.003 0.522 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.613 3.645 1.250" size="0.003 1.411 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.879 5.036 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.879 5.036 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="3.596 3.645 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.596 3.645 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="6.028 2.553 0.001" size="2.362 2.553 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.028 2.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.028 0.053 1.250" size="2.312 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="5.218 5.053 1.250" size="1.502 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.100 5.053 1.250" size="0.240 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="3.719 0.572 1.250" size="0.003 0.522 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="3.719 3.645 1.250" size="0.003 1.411 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.337 2.553 1.250" size="0.003 2.503 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="10.257 2.553 0.001" size="1.868 2.553 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.257 2.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.257 0.053 1.250" size="1.818 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.189 5.053 1.250" size="0.750 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.577 5.053 1.250" size="0.498 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.443 2.553 1.250" size="0.003 2.503 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.072 0.768 1.250" size="0.003 0.718 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.072 3.841 1.250" size="0.003 1.215 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="14.462 2.553 0.001" size="2.337 2.553 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.462 2.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.462 0.053 1.250" size="2.287 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.480 5.053 1.250" size="0.305 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.337 5.053 1.250" size="1.412 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.178 0.768 1.250" size="0.003 0.718 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.178 3.841 1.250" size="0.003 1.215 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.747 0.879 1.250" size="0.003 0.829 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.747 3.953 1.250" size="0.003 1.104 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="18.982 2.553 0.001" size="2.183 2.553 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.982 2.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="18.982 0.053 1.250" size="2.133 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="17.326 5.053 1.250" size="0.477 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="20.029 5.053 1.250" size="1.086 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.853 0.879 1.250" size="0.003 0.829 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="16.853 3.953 1.250" size="0.003 1.104 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="21.112 2.553 1.250" size="0.003 2.503 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.982 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.982 0.070 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="21.095 2.553 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.095 2.553 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="10.582 6.074 0.001" size="10.582 0.968 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.582 6.074 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.879 5.159 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.784 5.159 1.250" size="1.936 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.899 5.159 1.250" size="1.039 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.932 5.159 1.250" size="0.853 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="15.864 5.159 1.250" size="1.939 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.029 5.159 1.250" size="1.086 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="1.212 6.989 1.250" size="1.162 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.659 6.989 1.250" size="1.144 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.900 6.989 1.250" size="1.957 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="12.875 6.989 1.250" size="0.877 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.563 6.989 1.250" size="1.671 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.245 6.989 1.250" size="0.870 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.074 1.250" size="0.003 0.918 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="21.112 6.074 1.250" size="0.003 0.918 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="2.480 9.090 0.001" size="2.480 2.048 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.480 9.090 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.212 7.095 1.250" size="1.162 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.212 7.095 1.250" size="0.698 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.721 11.085 1.250" size="0.671 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.721 11.085 1.250" size="1.188 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.090 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.906 7.911 1.250" size="0.003 0.819 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.906 10.479 1.250" size="0.003 0.609 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="1.212 7.112 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.212 7.112 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="6.731 9.090 0.001" size="1.772 2.048 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.731 9.090 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.406 7.095 1.250" size="0.397 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="7.698 7.095 1.250" size="0.755 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.417 11.085 1.250" size="0.408 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="7.709 11.085 1.250" size="0.744 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.012 7.911 1.250" size="0.003 0.819 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.012 10.479 1.250" size="0.003 0.609 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.451 9.090 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.434 9.090 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.434 9.090 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="10.612 9.090 0.001" size="2.108 2.048 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.612 9.090 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.706 7.095 1.250" size="1.152 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.334 7.095 1.250" size="0.337 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.819 11.085 1.250" size="0.265 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.447 11.085 1.250" size="1.223 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="8.557 9.090 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.668 9.090 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.706 7.112 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.706 7.112 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
      <geom class="vis" group="1" type="box" pos="12.651 9.090 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.651 9.090 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="14.869 9.090 0.001" size="2.148 2.048 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.869 9.090 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.261 7.095 1.250" size="0.491 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.930 7.095 1.250" size="1.038 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="13.732 11.085 1.250" size="0.961 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.400 11.085 1.250" size="0.567 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.774 9.090 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.964 8.220 1.250" size="0.003 1.128 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.964 10.788 1.250" size="0.003 0.300 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.791 9.090 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.791 9.090 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="19.091 9.090 0.001" size="2.074 2.048 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.091 9.090 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.651 7.095 1.250" size="0.584 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="20.245 7.095 1.250" size="0.870 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.968 11.085 1.250" size="0.901 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="20.562 11.085 1.250" size="0.553 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.070 8.220 1.250" size="0.003 1.128 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.070 10.788 1.250" size="0.003 0.300 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.112 9.090 1.250" size="0.003 1.998 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.087 8.220 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.087 8.220 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
      <geom class="vis" group="1" type="box" pos="17.968 11.068 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.968 11.068 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="1.855 13.369 0.001" size="1.855 2.231 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.855 13.369 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.721 11.191 1.250" size="0.671 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.096 11.191 1.250" size="0.564 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="1.855 15.547 1.250" size="1.805 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.369 1.250" size="0.003 2.181 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.656 11.577 1.250" size="0.003 0.389 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.656 14.328 1.250" size="0.003 1.222 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.639 14.328 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.639 14.328 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="5.671 13.369 0.001" size="1.962 2.231 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.671 13.369 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.792 11.191 1.250" size="1.033 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="7.274 11.191 1.250" size="0.309 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="5.671 15.547 1.250" size="1.912 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.762 11.577 1.250" size="0.003 0.389 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.762 14.328 1.250" size="0.003 1.222 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="7.580 13.369 1.250" size="0.003 2.181 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.779 14.328 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.779 14.328 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="9.958 13.369 0.001" size="2.325 2.231 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.958 13.369 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.383 11.191 1.250" size="0.700 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.228 11.191 1.250" size="1.004 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.958 15.547 1.250" size="2.275 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.686 13.369 1.250" size="0.003 2.181 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="12.229 13.369 1.250" size="0.003 2.181 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.228 11.208 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.228 11.208 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="7.703 13.369 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.703 13.369 1.550" size="0.012 0.400 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="14.601 13.369 0.001" size="2.319 2.231 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.601 13.369 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.513 11.191 1.250" size="1.180 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.352 11.191 1.250" size="0.518 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.601 15.547 1.250" size="2.269 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.335 13.369 1.250" size="0.003 2.181 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.867 11.976 1.250" size="0.003 0.787 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.867 14.727 1.250" size="0.003 0.823 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="19.042 13.369 0.001" size="2.122 2.231 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.042 13.369 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.920 11.191 1.250" size="0.950 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.562 11.191 1.250" size="0.553 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.042 15.547 1.250" size="2.072 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.973 11.976 1.250" size="0.003 0.787 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.973 14.727 1.250" size="0.003 0.823 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.112 13.369 1.250" size="0.003 2.181 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.920 11.208 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.920 11.208 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="cylinder" pos="0.400 1.208 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 1.208 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 1.208 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 1.208 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="cylinder" pos="1.940 0.300 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.940 0.300 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="1.940 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="1.940 0.300 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="7.990 2.642 0.650" size="0.300 0.650" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.990 2.642 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="7.990 2.642 1.000" size="0.300" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.990 2.642 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="cylinder" pos="5.551 0.300 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.551 0.300 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.551 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.551 0.300 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="box" pos="4.066 3.663 0.375" size="0.300 0.600 0.375" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="4.066 3.663 0.725" size="0.300 0.600 0.025" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="4.066 3.083 0.350" size="0.270 0.020 0.350" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="4.066 4.243 0.350" size="0.270 0.020 0.350" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="8.840 3.467 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.840 3.467 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.840 3.467 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.840 3.467 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="8.890 0.922 0.375" size="0.400 0.650 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="8.890 0.922 0.725" size="0.400 0.650 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="8.550 0.332 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="9.230 0.332 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="8.550 1.512 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="9.230 1.512 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="11.324 0.450 0.900" size="0.400 0.350 0.900" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="11.324 0.450 0.900" size="0.400 0.350 0.900" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="11.324 0.810 0.900" size="0.380 0.012 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="15.999 0.300 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="15.999 0.300 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="15.999 0.510 0.380" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="15.999 0.510 0.760" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="15.999 0.510 1.140" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="15.999 0.510 1.520" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="12.425 0.498 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.425 0.498 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.425 0.498 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.425 0.498 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="20.765 1.678 0.375" size="0.300 0.600 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="20.765 1.678 0.725" size="0.300 0.600 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="20.765 2.258 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="20.765 1.098 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="box" pos="20.366 4.756 0.600" size="0.500 0.250 0.600" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="20.366 4.756 0.600" size="0.500 0.250 0.600" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="20.366 4.496 0.300" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="20.366 4.496 0.600" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="20.366 4.496 0.900" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="17.891 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="17.891 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="17.891 0.610 0.300" size="0.475 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="17.891 0.610 0.600" size="0.475 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="17.891 0.610 0.900" size="0.475 0.012 0.015" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="0.275 6.211 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 6.211 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="cylinder" pos="8.962 5.381 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.962 5.381 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="cylinder" pos="0.300 8.749 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 8.749 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 8.749 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 8.749 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="1.064 7.392 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="1.064 7.392 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="1.064 7.652 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="8.179 10.629 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="8.179 10.629 0.300" size="0.225 0.250 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="8.179 9.129 0.300" size="0.225 0.250 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="8.179 9.129 0.300" size="0.225 0.250 0.300" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="12.396 9.448 0.250" size="0.225 0.700 0.250" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="12.396 9.448 0.250" size="0.225 0.700 0.250" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="8.954 9.036 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.954 9.036 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.954 9.036 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.954 9.036 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="13.071 9.140 0.600" size="0.250 0.500 0.600" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="13.071 9.140 0.600" size="0.250 0.500 0.600" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="13.331 9.140 0.300" size="0.012 0.475 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="13.331 9.140 0.600" size="0.012 0.475 0.015" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="13.331 9.140 0.900" size="0.012 0.475 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="16.617 7.807 0.375" size="0.300 0.600 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="16.617 7.807 0.725" size="0.300 0.600 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="16.617 8.387 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="16.617 7.227 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="13.362 10.738 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.362 10.738 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.362 10.738 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.362 10.738 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="20.765 8.181 0.375" size="0.300 0.600 0.375" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="20.765 8.181 0.725" size="0.300 0.600 0.025" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="20.765 8.761 0.350" size="0.270 0.020 0.350" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="20.765 7.601 0.350" size="0.270 0.020 0.350" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="0.350 13.762 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 13.762 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 13.762 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 13.762 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 13.762 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="2.312 15.300 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="2.312 15.300 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="2.312 15.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="2.312 15.300 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="7.283 13.890 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="7.283 13.890 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="7.023 13.890 0.500" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="6.383 15.300 0.950" size="0.600 0.200 0.950" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="6.383 15.300 0.950" size="0.600 0.200 0.950" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="6.383 15.090 0.380" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="6.383 15.090 0.760" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="6.383 15.090 1.140" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="6.383 15.090 1.520" size="0.570 0.012 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="box" pos="11.757 12.635 0.400" size="0.425 0.950 0.400" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="11.707 12.635 0.210" size="0.375 0.950 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="12.082 12.635 0.400" size="0.100 0.950 0.400" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="11.707 13.505 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="11.707 11.765 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="box" pos="8.133 13.777 0.375" size="0.400 0.650 0.375" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="8.133 13.777 0.725" size="0.400 0.650 0.025" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="7.793 13.187 0.350" size="0.030 0.030 0.350" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="8.473 13.187 0.350" size="0.030 0.030 0.350" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="7.793 14.367 0.350" size="0.030 0.030 0.350" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="box" pos="8.473 14.367 0.350" size="0.030 0.030 0.350" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="10.679 15.200 0.600" size="0.750 0.300 0.600" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="10.679 15.200 0.600" size="0.750 0.300 0.600" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="12.782 14.222 0.300" size="0.400 0.850 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="12.782 14.222 0.300" size="0.400 0.850 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="cylinder" pos="16.520 14.923 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.520 14.923 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="16.520 14.923 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.520 14.923 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="15.105 15.200 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.105 15.200 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="15.105 15.200 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.105 15.200 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="box" pos="20.815 13.720 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="20.815 13.720 0.600" size="0.250 0.500 0.600" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="20.555 13.720 0.300" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="20.555 13.720 0.600" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="20.555 13.720 0.900" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="17.245 11.609 0.300" size="0.225 0.250 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="17.245 11.609 0.300" size="0.225 0.250 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="cylinder" pos="17.959 15.200 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="17.959 15.200 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="17.959 15.200 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="17.959 15.200 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
