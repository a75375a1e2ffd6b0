<mujoco model="house_0000">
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
    <light name="sun" pos="11.855 7.943 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="11.855 7.943 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="11.855 7.943 2.520" size="11.955 8.043 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="11.855 0.000 1.250" size="11.905 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="11.855 15.885 1.250" size="11.905 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.943 1.250" size="0.050 7.993 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="23.709 7.943 1.250" size="0.050 7.993 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.554 5.266 1.250" size="0.604 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="5.259 5.266 1.250" size="3.200 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="11.425 5.266 1.250" size="2.065 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="16.386 5.266 1.250" size="1.996 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="21.521 5.266 1.250" size="2.239 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="1.379 7.201 1.250" size="1.429 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.692 7.201 1.250" size="0.984 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="8.675 7.201 1.250" size="2.100 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="13.860 7.201 1.250" size="2.185 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="18.757 7.201 1.250" size="1.811 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="22.614 7.201 1.250" size="1.146 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.584 11.905 1.250" size="0.634 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="3.735 11.905 1.250" size="1.616 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="9.141 11.905 1.250" size="2.890 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="15.351 11.905 1.250" size="2.420 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="19.835 11.905 1.250" size="1.163 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="22.829 11.905 1.250" size="0.931 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="6.211 1.684 1.250" size="0.050 1.734 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="6.211 4.817 1.250" size="0.050 0.499 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="10.962 2.633 1.250" size="0.050 2.683 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="17.637 1.250 1.250" size="0.050 1.300 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="17.637 4.383 1.250" size="0.050 0.933 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="4.642 9.553 1.250" size="0.050 2.402 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="9.338 9.553 1.250" size="0.050 2.402 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="14.009 8.455 1.250" size="0.050 1.304 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_1" type="box" pos="14.009 11.307 1.250" size="0.050 0.648 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_4_0" type="box" pos="19.306 9.553 1.250" size="0.050 2.402 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="4.479 12.897 1.250" size="0.050 1.043 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_1" type="box" pos="4.479 15.388 1.250" size="0.050 0.547 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="7.744 13.030 1.250" size="0.050 1.176 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_1" type="box" pos="7.744 15.521 1.250" size="0.050 0.415 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="10.956 13.895 1.250" size="0.050 2.040 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="15.417 13.895 1.250" size="0.050 2.040 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_5_0" type="box" pos="20.022 12.650 1.250" size="0.050 0.796 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_5_1" type="box" pos="20.022 15.141 1.250" size="0.050 0.795 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.079 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.139 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.609 5.266 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.379 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.439 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.909 5.266 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.410 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.470 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.940 5.266 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.302 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.362 5.266 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.832 5.266 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.728 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.788 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.258 7.201 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.596 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.656 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.126 7.201 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.695 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.755 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.225 7.201 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.966 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.026 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.496 7.201 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.488 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.548 7.201 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.018 7.201 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.139 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.199 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.669 11.905 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.272 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.332 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.802 11.905 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.744 14.126 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.744 15.186 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.744 14.656 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.951 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.011 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.481 11.905 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.691 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.751 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.221 11.905 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.918 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.978 11.905 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="21.448 11.905 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.211 3.337 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.211 4.397 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.211 3.867 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.637 2.470 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.637 3.530 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.637 3.000 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.009 9.679 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.009 10.739 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.009 10.209 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.479 13.860 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.479 14.920 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.479 14.390 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.022 13.366 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.022 14.426 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.022 13.896 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="3.106 2.633 0.001" size="3.106 2.633 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="3.106 2.633 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="3.106 0.053 1.250" size="3.056 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.544 5.213 1.250" size="0.494 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.170 5.213 1.250" size="1.991 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.633 1.250" size="0.003 2.583 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.158 1.674 1.250" size="0.003 1.624 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.158 4.827 1.250" size="0.003 0.389 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.170 5.196 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.170 5.196 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
      <geom class="vis" group="1" type="box" pos="3.106 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.106 0.070 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="8.587 2.633 0.001" size="2.376 2.633 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.587 2.633 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.587 0.053 1.250" size="2.326 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="7.300 5.213 1.250" size="1.039 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.196 5.213 1.250" size="0.717 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.264 1.674 1.250" size="0.003 1.624 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.264 4.827 1.250" size="0.003 0.389 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.909 2.633 1.250" size="0.003 2.583 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="10.892 2.633 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.892 2.633 1.550" size="0.012 0.400 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="14.300 2.633 0.001" size="3.337 2.633 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.300 2.633 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.300 0.053 1.250" size="3.287 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="12.191 5.213 1.250" size="1.179 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.049 5.213 1.250" size="1.538 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.015 2.633 1.250" size="0.003 2.583 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.584 1.240 1.250" size="0.003 1.190 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.584 4.393 1.250" size="0.003 0.823 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.032 2.633 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.032 2.633 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="20.673 2.633 0.001" size="3.036 2.633 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="20.673 2.633 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="20.673 0.053 1.250" size="2.986 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.974 5.213 1.250" size="0.287 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.531 5.213 1.250" size="2.129 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.690 1.240 1.250" size="0.003 1.190 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="17.690 4.393 1.250" size="0.003 0.823 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="23.656 2.633 1.250" size="0.003 2.583 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="11.855 6.234 0.001" size="11.855 0.968 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.855 6.234 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.544 5.319 1.250" size="0.494 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.259 5.319 1.250" size="3.080 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.425 5.319 1.250" size="1.945 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.386 5.319 1.250" size="1.876 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="21.531 5.319 1.250" size="2.129 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="1.369 7.148 1.250" size="1.319 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="4.692 7.148 1.250" size="0.864 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.675 7.148 1.250" size="1.980 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.860 7.148 1.250" size="2.065 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="18.757 7.148 1.250" size="1.691 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="22.624 7.148 1.250" size="1.036 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.234 1.250" size="0.003 0.918 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="23.656 6.234 1.250" size="0.003 0.918 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 6.234 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 6.234 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="5.259 5.336 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="5.259 5.336 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.321 9.553 0.001" size="2.321 2.352 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.321 9.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.369 7.254 1.250" size="1.319 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.210 7.254 1.250" size="0.382 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.574 11.852 1.250" size="0.524 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.416 11.852 1.250" size="1.177 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.589 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="1.369 7.271 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="1.369 7.271 1.550" size="0.400 0.012 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="3.416 11.835 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.416 11.835 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="6.990 9.553 0.001" size="2.348 2.352 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.990 9.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.124 7.254 1.250" size="0.432 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.992 7.254 1.250" size="1.296 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.962 11.852 1.250" size="0.270 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.830 11.852 1.250" size="1.458 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.695 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.285 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.268 9.553 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.268 9.553 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="7.830 11.835 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.830 11.835 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="11.673 9.553 0.001" size="2.335 2.352 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.673 9.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="10.021 7.254 1.250" size="0.634 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="12.877 7.254 1.250" size="1.082 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="10.650 11.852 1.250" size="1.262 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.505 11.852 1.250" size="0.454 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.391 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.956 8.445 1.250" size="0.003 1.194 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.956 11.317 1.250" size="0.003 0.538 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="13.939 8.445 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.939 8.445 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="16.657 9.553 0.001" size="2.649 2.352 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.657 9.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="14.992 7.254 1.250" size="0.934 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.161 7.254 1.250" size="1.095 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.855 11.852 1.250" size="1.796 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.024 11.852 1.250" size="0.232 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.062 8.445 1.250" size="0.003 1.194 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.062 11.317 1.250" size="0.003 0.538 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.253 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.855 11.835 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.855 11.835 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="14.992 7.271 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.992 7.271 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="21.508 9.553 0.001" size="2.202 2.352 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.508 9.553 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="19.902 7.254 1.250" size="0.546 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="22.624 7.254 1.250" size="1.036 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="20.117 11.852 1.250" size="0.761 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="22.839 11.852 1.250" size="0.821 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="19.359 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="23.656 9.553 1.250" size="0.003 2.302 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.239 13.895 0.001" size="2.239 1.990 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.239 13.895 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.574 11.958 1.250" size="0.524 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.334 11.958 1.250" size="1.095 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="2.239 15.832 1.250" size="2.189 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.895 1.250" size="0.003 1.940 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.426 12.887 1.250" size="0.003 0.933 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="4.426 15.398 1.250" size="0.003 0.437 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="2.239 15.815 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.239 15.815 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="3.334 11.975 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.334 11.975 1.550" size="0.400 0.012 0.300" material="pic_chelsea"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="6.111 13.895 0.001" size="1.633 1.990 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.111 13.895 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.880 11.958 1.250" size="0.352 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.033 11.958 1.250" size="0.661 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="6.111 15.832 1.250" size="1.583 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.532 12.887 1.250" size="0.003 0.933 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.532 15.398 1.250" size="0.003 0.437 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.691 13.020 1.250" size="0.003 1.066 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.691 15.531 1.250" size="0.003 0.305 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.674 13.020 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.674 13.020 1.550" size="0.012 0.400 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="6.111 15.815 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="6.111 15.815 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="9.350 13.895 0.001" size="1.606 1.990 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.350 13.895 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.350 11.958 1.250" size="1.556 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="9.350 15.832 1.250" size="1.556 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.797 13.020 1.250" size="0.003 1.066 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.797 15.531 1.250" size="0.003 0.305 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="10.903 13.895 1.250" size="0.003 1.940 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="13.186 13.895 0.001" size="2.230 1.990 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.186 13.895 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.459 11.958 1.250" size="0.453 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="14.209 11.958 1.250" size="1.158 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="13.186 15.832 1.250" size="2.180 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.009 13.895 1.250" size="0.003 1.940 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="15.364 13.895 1.250" size="0.003 1.940 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.026 13.895 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.026 13.895 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="17.720 13.895 0.001" size="2.303 1.990 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="17.720 13.895 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.559 11.958 1.250" size="1.092 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.382 11.958 1.250" size="0.590 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="17.720 15.832 1.250" size="2.253 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="15.470 13.895 1.250" size="0.003 1.940 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.969 12.640 1.250" size="0.003 0.686 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.969 15.151 1.250" size="0.003 0.685 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="21.866 13.895 0.001" size="1.844 1.990 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="21.866 13.895 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="20.475 11.958 1.250" size="0.403 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.839 11.958 1.250" size="0.821 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="21.866 15.832 1.250" size="1.794 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.075 12.640 1.250" size="0.003 0.686 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="20.075 15.151 1.250" size="0.003 0.685 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="23.656 13.895 1.250" size="0.003 1.940 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="22.839 11.975 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="22.839 11.975 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="cylinder" pos="5.911 1.087 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.911 1.087 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.911 1.087 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.911 1.087 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="box" pos="0.475 1.945 0.500" size="0.375 0.650 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="0.475 1.945 0.500" size="0.375 0.650 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="box" pos="3.109 0.475 0.500" size="0.650 0.375 0.500" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.109 0.475 0.500" size="0.650 0.375 0.500" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="9.599 0.325 0.300" size="0.250 0.225 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="9.599 0.325 0.300" size="0.250 0.225 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="6.611 1.612 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.611 1.612 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.611 1.612 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.611 1.612 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="10.562 4.116 1.000" size="0.300 0.700 1.000" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="10.562 4.116 1.000" size="0.300 0.700 1.000" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="box" pos="8.091 0.350 0.600" size="0.500 0.250 0.600" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="8.091 0.350 0.600" size="0.500 0.250 0.600" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="8.091 0.610 0.300" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="8.091 0.610 0.600" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="8.091 0.610 0.900" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="11.287 4.371 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="11.287 4.371 0.250" size="0.225 0.700 0.250" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="15.530 4.841 0.450" size="0.325 0.325 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="15.530 4.841 0.450" size="0.325 0.325 0.450" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="11.387 1.279 0.450" size="0.325 0.325 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="11.387 1.279 0.450" size="0.325 0.325 0.450" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="23.214 0.300 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="23.214 0.300 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="23.214 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="23.214 0.300 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="cylinder" pos="22.313 4.866 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="22.313 4.866 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="22.313 4.866 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="22.313 4.866 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="20.304 0.300 0.950" size="0.600 0.200 0.950" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="20.304 0.300 0.950" size="0.600 0.200 0.950" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="20.304 0.510 0.380" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="20.304 0.510 0.760" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="20.304 0.510 1.140" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="20.304 0.510 1.520" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="13.130 6.901 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.130 6.901 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.130 6.901 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.130 6.901 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="0.325 9.025 0.250" size="0.225 0.700 0.250" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="0.325 9.025 0.250" size="0.225 0.700 0.250" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="box" pos="4.317 9.950 0.250" size="0.225 0.700 0.250" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="4.317 9.950 0.250" size="0.225 0.700 0.250" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="cylinder" pos="1.832 7.476 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="1.832 7.476 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="8.488 10.639 0.300" size="0.750 1.000 0.300" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="8.438 10.639 0.220" size="0.700 1.000 0.220" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="9.198 10.639 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="8.938 10.639 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="8.155 7.751 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="8.155 7.801 0.210" size="0.450 0.400 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="8.155 7.401 0.450" size="0.450 0.100 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="8.525 7.801 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="7.785 7.801 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="10.194 11.405 0.375" size="0.650 0.400 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="10.194 11.405 0.725" size="0.650 0.400 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="9.604 11.745 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="9.604 11.065 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="10.784 11.745 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="10.784 11.065 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="13.684 8.251 0.250" size="0.225 0.700 0.250" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="13.684 8.251 0.250" size="0.225 0.700 0.250" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="18.756 7.848 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="18.706 7.848 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="19.106 7.848 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="18.706 8.218 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="18.706 7.478 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="23.184 8.978 0.400" size="0.425 0.950 0.400" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="23.134 8.978 0.210" size="0.375 0.950 0.210" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="23.509 8.978 0.400" size="0.100 0.950 0.400" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="23.134 9.848 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="23.134 8.108 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="box" pos="19.606 9.804 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="19.606 9.804 0.950" size="0.200 0.600 0.950" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="19.816 9.804 0.380" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="19.816 9.804 0.760" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="19.816 9.804 1.140" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="19.816 9.804 1.520" size="0.012 0.570 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="3.708 12.330 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="3.708 12.330 0.450" size="0.325 0.325 0.450" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="0.275 14.787 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 14.787 0.500" size="0.175 0.500" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="box" pos="10.106 14.721 0.300" size="0.750 1.000 0.300" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="10.056 14.721 0.220" size="0.700 1.000 0.220" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="10.816 14.721 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="10.556 14.721 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="box" pos="8.897 12.230 0.300" size="0.250 0.225 0.300" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="box" pos="8.897 12.230 0.300" size="0.250 0.225 0.300" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="box" pos="12.055 15.485 1.000" size="0.700 0.300 1.000" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="12.055 15.485 1.000" size="0.700 0.300 1.000" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="14.567 14.555 0.300" size="0.750 1.000 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="14.517 14.555 0.220" size="0.700 1.000 0.220" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="15.277 14.555 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="box" pos="15.017 14.555 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="cylinder" pos="15.817 14.439 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.817 14.439 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="15.817 14.439 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.817 14.439 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="16.318 12.205 0.850" size="0.200 0.850" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.318 12.205 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.318 12.205 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.318 12.205 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="box" pos="23.359 12.592 0.500" size="0.250 0.500 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="23.359 12.592 0.500" size="0.250 0.500 0.500" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="23.099 12.592 0.500" size="0.012 0.475 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="box" pos="22.657 15.335 0.450" size="0.450 0.450 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="22.657 15.285 0.210" size="0.450 0.400 0.210" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="22.657 15.685 0.450" size="0.450 0.100 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="22.287 15.285 0.300" size="0.080 0.400 0.300" rgba="0.784 0.400 0.040 1"/>
      <geom class="vis" group="1" type="box" pos="23.027 15.285 0.300" size="0.080 0.400 0.300" rgba="0.784 0.400 0.040 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
