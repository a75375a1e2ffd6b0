<mujoco model="house_0013">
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
    <light name="sun" pos="9.770 7.902 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="9.770 7.902 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="9.770 7.902 2.520" size="9.870 8.002 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="9.770 0.000 1.250" size="9.820 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="9.770 15.804 1.250" size="9.820 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 7.902 1.250" size="0.050 7.952 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="19.539 7.902 1.250" size="0.050 7.952 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.540 4.456 1.250" size="0.590 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.069 4.456 1.250" size="2.039 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="8.501 4.456 1.250" size="1.493 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="11.843 4.456 1.250" size="0.949 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="15.683 4.456 1.250" size="1.991 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_5" type="box" pos="19.082 4.456 1.250" size="0.507 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.316 8.863 1.250" size="0.366 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.400 8.863 1.250" size="2.818 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.758 8.863 1.250" size="1.641 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="14.287 8.863 1.250" size="1.988 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="18.382 8.863 1.250" size="1.207 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="0.616 10.817 1.250" size="0.666 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="3.595 10.817 1.250" size="1.412 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="7.896 10.817 1.250" size="1.989 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="12.066 10.817 1.250" size="1.281 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="15.846 10.817 1.250" size="1.600 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_5" type="box" pos="18.968 10.817 1.250" size="0.621 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.243 2.228 1.250" size="0.050 2.278 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="7.695 2.228 1.250" size="0.050 2.278 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="11.741 2.228 1.250" size="0.050 2.278 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_4_0" type="box" pos="15.646 2.228 1.250" size="0.050 2.278 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="4.755 6.659 1.250" size="0.050 2.254 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="9.348 6.659 1.250" size="0.050 2.254 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="14.358 6.659 1.250" size="0.050 2.254 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="3.143 13.311 1.250" size="0.050 2.544 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="7.447 11.235 1.250" size="0.050 0.469 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_1" type="box" pos="7.447 14.229 1.250" size="0.050 1.625 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="11.774 13.311 1.250" size="0.050 2.544 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_4_0" type="box" pos="15.965 13.311 1.250" size="0.050 2.544 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="0.602 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.662 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.132 8.863 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.137 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.197 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.667 8.863 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.319 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.379 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.849 8.863 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.195 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.255 8.863 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.725 8.863 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.203 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.263 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.733 10.817 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.927 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.987 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.457 10.817 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.805 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.865 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.335 10.817 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.266 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.326 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.796 10.817 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.366 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.426 10.817 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.896 10.817 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.050 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.110 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.580 4.456 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.028 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.088 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.558 4.456 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.914 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.974 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.444 4.456 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.711 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.771 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.241 4.456 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.594 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.654 4.456 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.124 4.456 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.447 11.624 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.447 12.684 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.447 12.154 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.121 2.228 0.001" size="2.121 2.228 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.121 2.228 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.121 0.053 1.250" size="2.071 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.530 4.403 1.250" size="0.480 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="3.171 4.403 1.250" size="1.021 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="4.190 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="5.969 2.228 0.001" size="1.726 2.228 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.969 2.228 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.969 0.053 1.250" size="1.676 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="5.140 4.403 1.250" size="0.848 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.387 4.403 1.250" size="0.258 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="4.296 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.642 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="9.718 2.228 0.001" size="2.023 2.228 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.718 2.228 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.718 0.053 1.250" size="1.973 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.810 4.403 1.250" size="1.064 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.353 4.403 1.250" size="0.339 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="7.748 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.688 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="13.694 2.228 0.001" size="1.952 2.228 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.694 2.228 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.694 0.053 1.250" size="1.902 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="12.231 4.403 1.250" size="0.440 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="14.704 4.403 1.250" size="0.892 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="11.794 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="15.593 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="17.592 2.228 0.001" size="1.947 2.228 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="17.592 2.228 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.592 0.053 1.250" size="1.897 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.625 4.403 1.250" size="0.929 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.092 4.403 1.250" size="0.397 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="15.699 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.486 2.228 1.250" size="0.003 2.178 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.625 4.386 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.625 4.386 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="2.378 6.659 0.001" size="2.378 2.204 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.378 6.659 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.530 4.509 1.250" size="0.480 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.427 4.509 1.250" size="1.278 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.306 8.810 1.250" size="0.256 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.204 8.810 1.250" size="1.502 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="4.702 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.427 4.526 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="3.427 4.526 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="7.052 6.659 0.001" size="2.296 2.204 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.052 6.659 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.397 4.509 1.250" size="0.592 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.213 4.509 1.250" size="1.085 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.951 8.810 1.250" size="1.146 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="8.768 8.810 1.250" size="0.530 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.808 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.295 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="11.853 6.659 0.001" size="2.505 2.204 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.853 6.659 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.636 4.509 1.250" size="0.238 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="11.843 4.509 1.250" size="0.829 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.060 4.509 1.250" size="0.248 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="10.338 8.810 1.250" size="0.940 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="13.364 8.810 1.250" size="0.945 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="9.401 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="14.305 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="16.949 6.659 0.001" size="2.590 2.204 0.001" material="floor_stone" rgba="0.700 0.680 0.640 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.949 6.659 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.981 4.509 1.250" size="1.573 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="19.092 4.509 1.250" size="0.397 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.282 8.810 1.250" size="0.873 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="18.392 8.810 1.250" size="1.097 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.411 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="19.486 6.659 1.250" size="0.003 2.154 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.282 8.793 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.282 8.793 1.550" size="0.400 0.012 0.300" material="pic_astronaut"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="9.770 9.840 0.001" size="9.770 0.977 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.770 9.840 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.306 8.916 1.250" size="0.256 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="4.400 8.916 1.250" size="2.698 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="9.758 8.916 1.250" size="1.521 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.287 8.916 1.250" size="1.868 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.392 8.916 1.250" size="1.097 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.606 10.764 1.250" size="0.556 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="3.595 10.764 1.250" size="1.292 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="7.896 10.764 1.250" size="1.869 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="12.066 10.764 1.250" size="1.161 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.846 10.764 1.250" size="1.480 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="18.978 10.764 1.250" size="0.511 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.840 1.250" size="0.003 0.927 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="19.486 9.840 1.250" size="0.003 0.927 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="1.572 13.311 0.001" size="1.572 2.494 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.572 13.311 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.606 10.870 1.250" size="0.556 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="2.698 10.870 1.250" size="0.395 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="1.572 15.751 1.250" size="1.522 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="3.090 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="5.295 13.311 0.001" size="2.152 2.494 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.295 13.311 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.040 10.870 1.250" size="0.847 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="6.712 10.870 1.250" size="0.685 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.295 15.751 1.250" size="2.102 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.196 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="7.394 11.225 1.250" size="0.003 0.359 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="7.394 14.239 1.250" size="0.003 1.515 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="7.377 14.239 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.377 14.239 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="9.611 13.311 0.001" size="2.164 2.494 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.611 13.311 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.631 10.870 1.250" size="1.134 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.315 10.870 1.250" size="0.410 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.611 15.751 1.250" size="2.114 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.500 11.225 1.250" size="0.003 0.359 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.500 14.239 1.250" size="0.003 1.515 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.721 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.704 13.311 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.704 13.311 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="13.870 13.311 0.001" size="2.096 2.494 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.870 13.311 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.525 10.870 1.250" size="0.701 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.141 10.870 1.250" size="0.775 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="13.870 15.751 1.250" size="2.046 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.827 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="15.912 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.844 13.311 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.844 13.311 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
      <geom class="vis" group="1" type="box" pos="13.870 15.734 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="13.870 15.734 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="17.752 13.311 0.001" size="1.787 2.494 0.001" material="floor_green carpet" rgba="0.450 0.620 0.400 1"/>
      <geom class="vis" group="2" type="cylinder" pos="17.752 13.311 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="16.671 10.870 1.250" size="0.655 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="18.978 10.870 1.250" size="0.511 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="17.752 15.751 1.250" size="1.737 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="16.018 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="19.486 13.311 1.250" size="0.003 2.444 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="lm_033">
      <geom class="col" group="3" name="lm_033" type="box" pos="3.843 3.474 0.375" size="0.300 0.600 0.375" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.843 3.474 0.725" size="0.300 0.600 0.025" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="3.843 4.054 0.350" size="0.270 0.020 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="3.843 2.894 0.350" size="0.270 0.020 0.350" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_034">
      <geom class="col" group="3" name="lm_034" type="box" pos="3.918 1.060 0.300" size="0.225 0.250 0.300" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="3.918 1.060 0.300" size="0.225 0.250 0.300" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_035">
      <geom class="col" group="3" name="lm_035" type="box" pos="6.112 0.325 0.300" size="0.250 0.225 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="6.112 0.325 0.300" size="0.250 0.225 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="cylinder" pos="4.543 2.291 0.850" size="0.200 0.850" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.543 2.291 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.543 2.291 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.543 2.291 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="box" pos="10.539 0.425 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="10.539 0.425 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="cylinder" pos="7.970 1.948 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.970 1.948 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="box" pos="15.096 2.801 0.450" size="0.450 0.450 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="15.046 2.801 0.210" size="0.400 0.450 0.210" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="15.446 2.801 0.450" size="0.100 0.450 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="15.046 3.171 0.300" size="0.400 0.080 0.300" rgba="0.784 0.400 0.040 1"/>
      <geom class="vis" group="1" type="box" pos="15.046 2.431 0.300" size="0.400 0.080 0.300" rgba="0.784 0.400 0.040 1"/>
    </body>
    <body name="lm_040">
      <geom class="col" group="3" name="lm_040" type="box" pos="14.832 0.400 0.375" size="0.600 0.300 0.375" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="14.832 0.400 0.725" size="0.600 0.300 0.025" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="15.412 0.400 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="14.252 0.400 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_041">
      <geom class="col" group="3" name="lm_041" type="box" pos="12.091 0.696 0.600" size="0.250 0.500 0.600" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="12.091 0.696 0.600" size="0.250 0.500 0.600" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="12.351 0.696 0.300" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="12.351 0.696 0.600" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="12.351 0.696 0.900" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_042">
      <geom class="col" group="3" name="lm_042" type="box" pos="19.239 1.530 0.950" size="0.200 0.600 0.950" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="19.239 1.530 0.950" size="0.200 0.600 0.950" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 1.530 0.380" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 1.530 0.760" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 1.530 1.140" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 1.530 1.520" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="16.096 2.841 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.096 2.841 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.096 2.841 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.096 2.841 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="cylinder" pos="4.355 5.507 0.650" size="0.300 0.650" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.355 5.507 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.355 5.507 1.000" size="0.300" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.355 5.507 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="0.400 7.165 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 7.165 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="0.400 7.165 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="0.400 7.165 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="cylinder" pos="4.455 7.383 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.455 7.383 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.455 7.383 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.455 7.383 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="cylinder" pos="5.030 7.522 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.030 7.522 0.500" size="0.175 0.500" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="8.632 4.806 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="8.632 4.806 0.500" size="0.500 0.250 0.500" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="8.632 5.066 0.500" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="box" pos="9.848 6.935 0.300" size="0.400 0.850 0.300" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="9.848 6.935 0.300" size="0.400 0.850 0.300" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="13.858 7.281 0.300" size="0.400 0.850 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="13.858 7.281 0.300" size="0.400 0.850 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="box" pos="19.089 6.841 0.900" size="0.350 0.400 0.900" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="19.089 6.841 0.900" size="0.350 0.400 0.900" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="18.729 6.841 0.900" size="0.012 0.380 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="14.758 5.531 0.650" size="0.300 0.650" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="14.758 5.531 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="14.758 5.531 1.000" size="0.300" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="14.758 5.531 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="cylinder" pos="15.153 8.413 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.153 8.413 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.153 8.413 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.153 8.413 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="3.800 9.163 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.800 9.163 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.800 9.163 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.800 9.163 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="1.391 15.279 0.400" size="0.950 0.425 0.400" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="1.391 15.229 0.210" size="0.950 0.375 0.210" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="1.391 15.604 0.400" size="0.950 0.100 0.400" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="0.521 15.229 0.300" size="0.080 0.375 0.300" rgba="0.680 0.096 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.261 15.229 0.300" size="0.080 0.375 0.300" rgba="0.680 0.096 0.080 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="box" pos="0.500 12.975 0.375" size="0.400 0.650 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="0.500 12.975 0.725" size="0.400 0.650 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="0.160 12.385 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="0.840 12.385 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="0.160 13.565 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="0.840 13.565 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="box" pos="2.593 13.180 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="2.543 13.180 0.210" size="0.400 0.450 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="2.943 13.180 0.450" size="0.100 0.450 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="2.543 13.550 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.543 12.810 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="box" pos="7.097 14.508 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="7.097 14.508 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="6.837 14.508 0.500" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="3.493 12.963 0.500" size="0.250 0.500 0.500" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="3.493 12.963 0.500" size="0.250 0.500 0.500" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="3.753 12.963 0.500" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="cylinder" pos="4.233 15.404 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="4.233 15.404 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="4.233 15.404 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="4.233 15.404 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="cylinder" pos="8.860 15.529 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.860 15.529 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="cylinder" pos="11.499 15.062 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.499 15.062 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="15.615 11.759 0.500" size="0.250 0.500 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="15.615 11.759 0.500" size="0.250 0.500 0.500" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="15.355 11.759 0.500" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="cylinder" pos="12.174 12.501 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.174 12.501 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="12.174 12.501 1.000" size="0.300" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.174 12.501 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="cylinder" pos="15.565 14.422 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.565 14.422 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="15.565 14.422 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.565 14.422 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="19.015 15.354 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.015 15.354 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.015 15.354 0.150" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.015 15.354 0.750" size="0.360 0.025" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="box" pos="16.265 15.008 0.950" size="0.200 0.600 0.950" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="16.265 15.008 0.950" size="0.200 0.600 0.950" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="16.475 15.008 0.380" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="16.475 15.008 0.760" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="16.475 15.008 1.140" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="box" pos="16.475 15.008 1.520" size="0.012 0.570 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="box" pos="19.239 12.841 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="19.239 12.841 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 12.841 0.380" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 12.841 0.760" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 12.841 1.140" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="19.029 12.841 1.520" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
