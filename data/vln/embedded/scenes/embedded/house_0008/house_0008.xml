<mujoco model="house_0008">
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
    <light name="sun" pos="11.130 10.160 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="11.130 10.160 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="11.130 10.160 2.520" size="11.230 10.260 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="11.130 0.000 1.250" size="11.180 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="11.130 20.321 1.250" size="11.180 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 10.160 1.250" size="0.050 10.210 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="22.261 10.160 1.250" size="0.050 10.210 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="1.445 3.836 1.250" size="1.495 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="5.434 3.836 1.250" size="1.593 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="11.497 3.836 1.250" size="3.570 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="17.245 3.836 1.250" size="1.278 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="20.867 3.836 1.250" size="1.444 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.269 8.318 1.250" size="1.319 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.649 8.318 1.250" size="1.162 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="8.979 8.318 1.250" size="2.268 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="13.261 8.318 1.250" size="1.114 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="17.662 8.318 1.250" size="2.387 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="21.630 8.318 1.250" size="0.681 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.721 10.275 1.250" size="0.771 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="4.785 10.275 1.250" size="2.393 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="10.080 10.275 1.250" size="2.002 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="14.402 10.275 1.250" size="1.419 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="18.369 10.275 1.250" size="1.648 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="21.614 10.275 1.250" size="0.697 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="1.025 15.447 1.250" size="1.075 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="4.904 15.447 1.250" size="1.905 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="9.688 15.447 1.250" size="1.978 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="14.087 15.447 1.250" size="1.521 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="18.226 15.447 1.250" size="1.718 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_5" type="box" pos="21.578 15.447 1.250" size="0.733 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="6.164 1.918 1.250" size="0.050 1.968 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="11.306 0.534 1.250" size="0.050 0.584 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_1" type="box" pos="11.306 2.951 1.250" size="0.050 0.934 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="16.843 1.918 1.250" size="0.050 1.968 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="4.928 6.077 1.250" size="0.050 2.291 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="9.302 4.751 1.250" size="0.050 0.965 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_1" type="box" pos="9.302 7.492 1.250" size="0.050 0.876 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="13.282 6.077 1.250" size="0.050 2.291 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_0" type="box" pos="17.113 6.077 1.250" size="0.050 2.291 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.946 12.861 1.250" size="0.050 2.636 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="8.819 12.861 1.250" size="0.050 2.636 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="13.715 12.861 1.250" size="0.050 2.636 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="18.500 10.815 1.250" size="0.050 0.590 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_1" type="box" pos="18.500 13.901 1.250" size="0.050 1.596 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="3.939 17.884 1.250" size="0.050 2.487 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="9.530 15.796 1.250" size="0.050 0.399 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_1" type="box" pos="9.530 18.733 1.250" size="0.050 1.637 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="13.695 16.162 1.250" size="0.050 0.765 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_1" type="box" pos="13.695 19.099 1.250" size="0.050 1.272 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_4_0" type="box" pos="18.195 17.884 1.250" size="0.050 2.487 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="2.507 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.567 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.037 8.318 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.731 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.791 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.261 8.318 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.167 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.227 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.697 8.318 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.295 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.355 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.825 8.318 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.969 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.029 8.318 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.499 8.318 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.411 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.471 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.941 10.275 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.098 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.158 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.628 10.275 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.003 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.063 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.533 10.275 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.741 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.801 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.271 10.275 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.937 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.997 10.275 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.467 10.275 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.020 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.080 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.550 15.447 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.729 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.789 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.259 15.447 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.586 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.646 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.116 15.447 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.528 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.588 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.058 15.447 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.865 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.925 15.447 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.395 15.447 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.861 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.921 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.391 3.836 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.947 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.007 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.477 3.836 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.987 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.047 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.517 3.836 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.443 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.503 3.836 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.973 3.836 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.306 1.037 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.306 2.097 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.306 1.567 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.302 5.636 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.302 6.696 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.302 6.166 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.500 11.325 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.500 12.385 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.500 11.855 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.530 16.116 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.530 17.176 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.530 16.646 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.695 16.847 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.695 17.907 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.695 17.377 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="3.082 1.918 0.001" size="3.082 1.918 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="3.082 1.918 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="3.082 0.053 1.250" size="3.032 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="1.435 3.783 1.250" size="1.385 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="5.037 3.783 1.250" size="1.077 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 1.918 1.250" size="0.003 1.868 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="6.111 1.918 1.250" size="0.003 1.868 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="3.082 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.082 0.070 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="8.735 1.918 0.001" size="2.571 1.918 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.735 1.918 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.735 0.053 1.250" size="2.521 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.560 3.783 1.250" size="0.346 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.651 3.783 1.250" size="1.605 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="6.217 1.918 1.250" size="0.003 1.868 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.253 0.524 1.250" size="0.003 0.474 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.253 2.961 1.250" size="0.003 0.824 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="14.075 1.918 0.001" size="2.768 1.918 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.075 1.918 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.075 0.053 1.250" size="2.718 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.152 3.783 1.250" size="1.795 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="16.440 3.783 1.250" size="0.353 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="11.359 0.524 1.250" size="0.003 0.474 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="11.359 2.961 1.250" size="0.003 0.824 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="16.790 1.918 1.250" size="0.003 1.868 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="14.075 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.075 0.070 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
      <geom class="vis" group="1" type="box" pos="13.152 3.766 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.152 3.766 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="19.552 1.918 0.001" size="2.709 1.918 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.552 1.918 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.552 0.053 1.250" size="2.659 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.648 3.783 1.250" size="0.755 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.877 3.783 1.250" size="1.334 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.896 1.918 1.250" size="0.003 1.868 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.208 1.918 1.250" size="0.003 1.868 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.552 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="19.552 0.070 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="2.464 6.077 0.001" size="2.464 2.241 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.464 6.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.435 3.889 1.250" size="1.385 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.419 3.889 1.250" size="0.459 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="1.259 8.265 1.250" size="1.209 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.242 8.265 1.250" size="0.635 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.875 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="7.115 6.077 0.001" size="2.187 2.241 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.115 6.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.942 3.889 1.250" size="0.964 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.649 3.889 1.250" size="0.603 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="5.335 8.265 1.250" size="0.357 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="8.042 8.265 1.250" size="1.210 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.981 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="9.249 4.741 1.250" size="0.003 0.855 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="9.249 7.502 1.250" size="0.003 0.766 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="11.292 6.077 0.001" size="1.990 2.241 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.292 6.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.292 3.889 1.250" size="1.940 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="10.240 8.265 1.250" size="0.888 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.750 8.265 1.250" size="0.482 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.355 4.741 1.250" size="0.003 0.855 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.355 7.502 1.250" size="0.003 0.766 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.229 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.372 4.741 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.372 4.741 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="13.212 6.077 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.212 6.077 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="15.198 6.077 0.001" size="1.916 2.241 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.198 6.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.140 3.889 1.250" size="0.808 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.575 3.889 1.250" size="0.488 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.794 8.265 1.250" size="0.462 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.229 8.265 1.250" size="0.834 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.335 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="17.060 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.229 8.248 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.229 8.248 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="19.687 6.077 0.001" size="2.574 2.241 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.687 6.077 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.783 3.889 1.250" size="0.620 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.877 3.889 1.250" size="1.334 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.546 8.265 1.250" size="1.383 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.640 8.265 1.250" size="0.571 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.166 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.208 6.077 1.250" size="0.003 2.191 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.183 6.077 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.183 6.077 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="18.546 8.248 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.546 8.248 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="11.130 9.297 0.001" size="11.130 0.979 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.130 9.297 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.259 8.371 1.250" size="1.209 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="4.649 8.371 1.250" size="1.042 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="8.979 8.371 1.250" size="2.148 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="13.261 8.371 1.250" size="0.994 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.662 8.371 1.250" size="2.267 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.640 8.371 1.250" size="0.571 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.711 10.222 1.250" size="0.661 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="4.785 10.222 1.250" size="2.273 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="10.080 10.222 1.250" size="1.882 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.402 10.222 1.250" size="1.299 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.369 10.222 1.250" size="1.528 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="21.624 10.222 1.250" size="0.587 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.297 1.250" size="0.003 0.929 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="22.208 9.297 1.250" size="0.003 0.929 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.473 12.861 0.001" size="2.473 2.586 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.473 12.861 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.711 10.328 1.250" size="0.661 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.704 10.328 1.250" size="1.192 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="1.015 15.394 1.250" size="0.965 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.008 15.394 1.250" size="0.888 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.893 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="6.883 12.861 0.001" size="1.937 2.586 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.883 12.861 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="6.027 10.328 1.250" size="1.031 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.484 10.328 1.250" size="0.286 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="5.843 15.394 1.250" size="0.847 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.299 15.394 1.250" size="0.470 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.999 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.766 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="11.267 12.861 0.001" size="2.448 2.586 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.267 12.861 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.416 10.328 1.250" size="1.547 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.384 10.328 1.250" size="0.281 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="10.208 15.394 1.250" size="1.338 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.176 15.394 1.250" size="0.490 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="8.872 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.662 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="16.107 12.861 0.001" size="2.392 2.586 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.107 12.861 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.733 10.328 1.250" size="0.968 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="17.645 10.328 1.250" size="0.804 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="14.626 15.394 1.250" size="0.861 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="17.539 15.394 1.250" size="0.911 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.768 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="18.447 10.805 1.250" size="0.003 0.480 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="18.447 13.911 1.250" size="0.003 1.486 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="13.785 12.861 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.785 12.861 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
      <geom class="vis" group="1" type="box" pos="18.430 13.911 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.430 13.911 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="20.380 12.861 0.001" size="1.881 2.586 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.380 12.861 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.223 10.328 1.250" size="0.674 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.624 10.328 1.250" size="0.587 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="19.187 15.394 1.250" size="0.637 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.588 15.394 1.250" size="0.623 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.553 10.805 1.250" size="0.003 0.480 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.553 13.911 1.250" size="0.003 1.486 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="22.208 12.861 1.250" size="0.003 2.536 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="1.970 17.884 0.001" size="1.970 2.437 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.970 17.884 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.015 15.500 1.250" size="0.965 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.504 15.500 1.250" size="0.385 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="1.970 20.268 1.250" size="1.920 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 17.884 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.886 17.884 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="6.735 17.884 0.001" size="2.795 2.437 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.735 17.884 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.339 15.500 1.250" size="1.350 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.655 15.500 1.250" size="0.825 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="6.735 20.268 1.250" size="2.745 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.992 17.884 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.477 15.786 1.250" size="0.003 0.289 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.477 18.743 1.250" size="0.003 1.527 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="11.613 17.884 0.001" size="2.082 2.437 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.613 17.884 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.563 15.500 1.250" size="0.983 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.166 15.500 1.250" size="0.480 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="11.613 20.268 1.250" size="2.032 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="9.583 15.786 1.250" size="0.003 0.289 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="9.583 18.743 1.250" size="0.003 1.527 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.642 16.152 1.250" size="0.003 0.655 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="13.642 19.109 1.250" size="0.003 1.162 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="15.945 17.884 0.001" size="2.250 2.437 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.945 17.884 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.616 15.500 1.250" size="0.871 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="17.386 15.500 1.250" size="0.759 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.945 20.268 1.250" size="2.200 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.748 16.152 1.250" size="0.003 0.655 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.748 19.109 1.250" size="0.003 1.162 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="18.142 17.884 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.765 19.109 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.765 19.109 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="18.125 17.884 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="18.125 17.884 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_19">
      <geom class="vis" group="2" name="floor_room_19" type="box" pos="20.228 17.884 0.001" size="2.033 2.437 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.228 17.884 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.035 15.500 1.250" size="0.790 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="21.588 15.500 1.250" size="0.623 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="20.228 20.268 1.250" size="1.983 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="18.248 17.884 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="22.208 17.884 1.250" size="0.003 2.387 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="0.350 0.782 0.500" size="0.250 0.500 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 0.782 0.500" size="0.250 0.500 0.500" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 0.782 0.500" size="0.012 0.475 0.015" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="cylinder" pos="5.764 1.181 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.764 1.181 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.764 1.181 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.764 1.181 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="0.450 2.522 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 2.522 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 2.522 0.150" size="0.360 0.025" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 2.522 0.750" size="0.360 0.025" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="6.564 0.665 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.564 0.665 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.564 0.665 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.564 0.665 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="9.297 0.325 0.300" size="0.250 0.225 0.300" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="9.297 0.325 0.300" size="0.250 0.225 0.300" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="10.646 3.536 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.646 3.536 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.646 3.536 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.646 3.536 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="16.518 1.607 0.300" size="0.225 0.800 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="16.518 1.607 0.300" size="0.225 0.800 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="13.266 3.336 0.375" size="0.650 0.400 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="13.266 3.336 0.725" size="0.650 0.400 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="12.676 3.676 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="12.676 2.996 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="13.856 3.676 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="13.856 2.996 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="19.945 0.325 0.250" size="0.700 0.225 0.250" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="19.945 0.325 0.250" size="0.700 0.225 0.250" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="17.779 0.500 0.375" size="0.650 0.400 0.375" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="17.779 0.500 0.725" size="0.650 0.400 0.025" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="18.369 0.160 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.369 0.840 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="17.189 0.160 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="17.189 0.840 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="21.161 3.536 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.161 3.536 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.161 3.536 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.161 3.536 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="4.428 5.768 0.375" size="0.400 0.650 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="4.428 5.768 0.725" size="0.400 0.650 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="4.768 6.358 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="4.088 6.358 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="4.768 5.178 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="4.088 5.178 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="cylinder" pos="0.926 4.286 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.926 4.286 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.926 4.286 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.926 4.286 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="0.450 5.948 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 5.948 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 5.948 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.450 5.948 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="5.828 4.261 0.450" size="0.325 0.325 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="5.828 4.261 0.450" size="0.325 0.325 0.450" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="12.732 6.439 0.450" size="0.450 0.450 0.450" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="12.682 6.439 0.210" size="0.400 0.450 0.210" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="13.082 6.439 0.450" size="0.100 0.450 0.450" rgba="0.120 0.620 0.200 1"/>
      <geom class="vis" group="1" type="box" pos="12.682 6.809 0.300" size="0.400 0.080 0.300" rgba="0.096 0.496 0.160 1"/>
      <geom class="vis" group="1" type="box" pos="12.682 6.069 0.300" size="0.400 0.080 0.300" rgba="0.096 0.496 0.160 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="11.602 4.311 0.500" size="0.650 0.375 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="11.602 4.311 0.500" size="0.650 0.375 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="16.813 6.371 0.950" size="0.200 0.600 0.950" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="16.813 6.371 0.950" size="0.200 0.600 0.950" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="16.603 6.371 0.380" size="0.012 0.570 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="16.603 6.371 0.760" size="0.012 0.570 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="16.603 6.371 1.140" size="0.012 0.570 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="16.603 6.371 1.520" size="0.012 0.570 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="17.513 5.714 0.375" size="0.300 0.600 0.375" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="17.513 5.714 0.725" size="0.300 0.600 0.025" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="17.513 5.134 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="17.513 6.294 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="21.861 4.888 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.861 4.888 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="21.861 4.888 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.861 4.888 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="0.300 9.147 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 9.147 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 9.147 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 9.147 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="4.546 13.483 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.546 13.483 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.546 13.483 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.546 13.483 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="0.350 11.420 0.500" size="0.250 0.500 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 11.420 0.500" size="0.250 0.500 0.500" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 11.420 0.500" size="0.012 0.475 0.015" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="0.300 14.306 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 14.306 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 14.306 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.300 14.306 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="5.634 10.550 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.634 10.550 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="8.394 13.537 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="8.394 13.537 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="cylinder" pos="13.315 12.977 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.315 12.977 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="13.315 12.977 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.315 12.977 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="box" pos="9.169 14.551 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="9.169 14.551 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="9.429 14.551 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="9.429 14.551 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="9.429 14.551 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="box" pos="9.169 12.069 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="9.169 12.069 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="9.429 12.069 0.300" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="9.429 12.069 0.600" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="9.429 12.069 0.900" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="box" pos="18.150 13.610 0.600" size="0.250 0.500 0.600" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="18.150 13.610 0.600" size="0.250 0.500 0.600" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="17.890 13.610 0.300" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="17.890 13.610 0.600" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="17.890 13.610 0.900" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="14.040 14.411 0.300" size="0.225 0.250 0.300" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="14.040 14.411 0.300" size="0.225 0.250 0.300" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="cylinder" pos="18.800 13.929 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.800 13.929 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.800 13.929 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.800 13.929 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="cylinder" pos="21.961 11.507 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.961 11.507 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.961 11.507 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.961 11.507 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="cylinder" pos="21.961 15.002 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.961 15.002 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.961 15.002 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.961 15.002 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="cylinder" pos="2.270 19.921 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="2.270 19.921 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="2.270 19.921 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="2.270 19.921 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="cylinder" pos="0.942 19.921 0.650" size="0.300 0.650" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.942 19.921 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.942 19.921 1.000" size="0.300" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.942 19.921 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="box" pos="3.614 19.422 0.300" size="0.225 0.250 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.614 19.422 0.300" size="0.225 0.250 0.300" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="box" pos="8.061 19.971 0.500" size="0.500 0.250 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="8.061 19.971 0.500" size="0.500 0.250 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="8.061 19.711 0.500" size="0.475 0.012 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="box" pos="5.420 19.996 0.250" size="0.700 0.225 0.250" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="5.420 19.996 0.250" size="0.700 0.225 0.250" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="cylinder" pos="4.389 17.584 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.389 17.584 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.389 17.584 0.150" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.389 17.584 0.750" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="cylinder" pos="4.502 15.897 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.502 15.897 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.502 15.897 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.502 15.897 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="box" pos="12.106 19.796 0.400" size="0.950 0.425 0.400" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="12.106 19.746 0.210" size="0.950 0.375 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="12.106 20.121 0.400" size="0.950 0.100 0.400" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="11.236 19.746 0.300" size="0.080 0.375 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="12.976 19.746 0.300" size="0.080 0.375 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="box" pos="10.030 18.917 0.375" size="0.400 0.650 0.375" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="10.030 18.917 0.725" size="0.400 0.650 0.025" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="9.690 18.327 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="10.370 18.327 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="9.690 19.507 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="10.370 19.507 0.350" size="0.030 0.030 0.350" rgba="0.522 0.468 0.055 1"/>
    </body>
    <body name="lm_090">
      <geom class="col" group="3" name="lm_090" type="box" pos="17.870 16.158 0.300" size="0.225 0.250 0.300" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="17.870 16.158 0.300" size="0.225 0.250 0.300" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_091">
      <geom class="col" group="3" name="lm_091" type="cylinder" pos="13.995 19.889 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.995 19.889 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.995 19.889 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.995 19.889 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_092">
      <geom class="col" group="3" name="lm_092" type="cylinder" pos="18.645 18.845 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="18.645 18.845 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.645 18.845 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="18.645 18.845 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_093">
      <geom class="col" group="3" name="lm_093" type="box" pos="21.936 18.047 0.250" size="0.225 0.700 0.250" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="21.936 18.047 0.250" size="0.225 0.700 0.250" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_094">
      <geom class="col" group="3" name="lm_094" type="cylinder" pos="21.545 19.921 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.545 19.921 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="21.545 19.921 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.545 19.921 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
