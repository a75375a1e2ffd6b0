<mujoco model="house_1014">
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
    <light name="sun" pos="10.845 9.390 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="10.845 9.390 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="10.845 9.390 2.520" size="10.945 9.490 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="10.845 0.000 1.250" size="10.895 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="10.845 18.781 1.250" size="10.895 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 9.390 1.250" size="0.050 9.440 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="21.691 9.390 1.250" size="0.050 9.440 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.647 4.473 1.250" size="0.697 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="3.802 4.473 1.250" size="1.557 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="9.379 4.473 1.250" size="3.120 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="16.153 4.473 1.250" size="2.753 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_4" type="box" pos="20.773 4.473 1.250" size="0.967 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.737 8.667 1.250" size="0.787 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="3.762 8.667 1.250" size="1.337 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="7.594 8.667 1.250" size="1.595 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="12.395 8.667 1.250" size="2.306 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="17.409 8.667 1.250" size="1.807 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_5" type="box" pos="20.928 8.667 1.250" size="0.813 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_0" type="box" pos="1.902 10.615 1.250" size="1.952 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_1" type="box" pos="6.746 10.615 1.250" size="1.992 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_2" type="box" pos="11.140 10.615 1.250" size="1.502 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_3" type="box" pos="16.524 10.615 1.250" size="2.982 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h3_4" type="box" pos="21.073 10.615 1.250" size="0.668 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_0" type="box" pos="0.857 14.786 1.250" size="0.907 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_1" type="box" pos="4.496 14.786 1.250" size="1.832 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_2" type="box" pos="8.027 14.786 1.250" size="0.799 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_3" type="box" pos="11.942 14.786 1.250" size="2.216 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_4" type="box" pos="17.274 14.786 1.250" size="2.216 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h4_5" type="box" pos="21.066 14.786 1.250" size="0.675 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="4.550 2.236 1.250" size="0.050 2.286 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="9.624 2.236 1.250" size="0.050 2.286 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_0" type="box" pos="16.096 1.045 1.250" size="0.050 1.095 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_3_1" type="box" pos="16.096 3.781 1.250" size="0.050 0.742 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_1_0" type="box" pos="3.685 6.570 1.250" size="0.050 2.147 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_2_0" type="box" pos="7.715 6.570 1.250" size="0.050 2.147 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_0" type="box" pos="11.764 4.848 1.250" size="0.050 0.425 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_3_1" type="box" pos="11.764 7.445 1.250" size="0.050 1.272 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v1_4_0" type="box" pos="16.259 6.570 1.250" size="0.050 2.147 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_1_0" type="box" pos="5.411 12.701 1.250" size="0.050 2.136 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_0" type="box" pos="11.028 11.694 1.250" size="0.050 1.129 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_2_1" type="box" pos="11.028 14.279 1.250" size="0.050 0.557 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v3_3_0" type="box" pos="15.769 12.701 1.250" size="0.050 2.136 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_1_0" type="box" pos="4.408 16.784 1.250" size="0.050 2.047 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_2_0" type="box" pos="8.194 16.784 1.250" size="0.050 2.047 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_3_0" type="box" pos="12.894 16.784 1.250" size="0.050 2.047 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v4_4_0" type="box" pos="17.586 16.784 1.250" size="0.050 2.047 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.445 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.505 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.975 8.667 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.019 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.079 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.549 8.667 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.109 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="10.169 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.639 8.667 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.621 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.681 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.151 8.667 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.136 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.196 8.667 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.666 8.667 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="3.774 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.834 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="4.304 10.615 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.658 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.718 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.188 10.615 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.562 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.622 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.092 10.615 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.425 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.485 10.615 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.955 10.615 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.684 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.744 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.214 14.786 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.248 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.308 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.778 14.786 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="8.746 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.806 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="9.276 14.786 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.078 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="15.138 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="14.608 14.786 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.410 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="20.470 14.786 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.940 14.786 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.265 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.325 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.795 4.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.279 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.339 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.809 4.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.419 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="13.479 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.949 4.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="18.826 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.886 4.473 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="19.356 4.473 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.096 2.059 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.096 3.119 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.096 2.589 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.764 5.193 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.764 6.253 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.764 5.723 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.028 12.743 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.028 13.803 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.028 13.273 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.275 2.236 0.001" size="2.275 2.236 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.275 2.236 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.275 0.053 1.250" size="2.225 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.637 4.420 1.250" size="0.587 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="3.432 4.420 1.250" size="1.067 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.236 1.250" size="0.003 2.186 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.497 2.236 1.250" size="0.003 2.186 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="4.480 2.236 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.480 2.236 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="2.275 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.275 0.070 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="7.087 2.236 0.001" size="2.537 2.236 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="7.087 2.236 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.087 0.053 1.250" size="2.487 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.919 4.420 1.250" size="0.320 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="7.977 4.420 1.250" size="1.597 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.603 2.236 1.250" size="0.003 2.186 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="9.571 2.236 1.250" size="0.003 2.186 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="12.860 2.236 0.001" size="3.236 2.236 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="12.860 2.236 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.860 0.053 1.250" size="3.186 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="11.027 4.420 1.250" size="1.353 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.782 4.420 1.250" size="1.263 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.677 2.236 1.250" size="0.003 2.186 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.043 1.035 1.250" size="0.003 0.985 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="16.043 3.791 1.250" size="0.003 0.632 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.860 0.070 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.860 0.070 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
      <geom class="vis" group="1" type="box" pos="11.027 4.403 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.027 4.403 1.550" size="0.400 0.012 0.300" material="pic_coffee"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="18.893 2.236 0.001" size="2.798 2.236 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.893 2.236 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="18.893 0.053 1.250" size="2.748 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="17.466 4.420 1.250" size="1.320 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="20.783 4.420 1.250" size="0.857 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.149 1.035 1.250" size="0.003 0.985 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.149 3.791 1.250" size="0.003 0.632 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="21.638 2.236 1.250" size="0.003 2.186 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="16.166 1.035 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.166 1.035 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="21.621 2.236 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.621 2.236 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="1.843 6.570 0.001" size="1.843 2.097 0.001" material="floor_blue tiles" rgba="0.620 0.780 0.900 1"/>
      <geom class="vis" group="2" type="cylinder" pos="1.843 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.637 4.526 1.250" size="0.587 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.000 4.526 1.250" size="0.635 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.727 8.614 1.250" size="0.677 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.090 8.614 1.250" size="0.545 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="3.632 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="5.700 6.570 0.001" size="2.015 2.097 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="5.700 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.487 4.526 1.250" size="0.752 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.022 4.526 1.250" size="0.643 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.357 8.614 1.250" size="0.622 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="6.892 8.614 1.250" size="0.773 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="3.738 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.662 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="9.740 6.570 0.001" size="2.024 2.097 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.740 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.740 4.526 1.250" size="1.974 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="8.417 8.614 1.250" size="0.652 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="10.961 8.614 1.250" size="0.753 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="7.768 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.711 4.838 1.250" size="0.003 0.315 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="11.711 7.455 1.250" size="0.003 1.162 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="9.740 4.543 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="9.740 4.543 1.550" size="0.400 0.012 0.300" material="pic_moon"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="14.012 6.570 0.001" size="2.247 2.097 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="14.012 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="12.097 4.526 1.250" size="0.283 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="14.864 4.526 1.250" size="1.345 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="13.198 8.614 1.250" size="1.383 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="15.965 8.614 1.250" size="0.244 0.003 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.817 4.838 1.250" size="0.003 0.315 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.817 7.455 1.250" size="0.003 1.162 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="16.206 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.500 0.720 0.950 1"/>
      <geom class="vis" group="1" type="box" pos="11.834 7.455 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.834 7.455 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="room_08">
      <geom class="vis" group="2" name="floor_room_08" type="box" pos="18.975 6.570 0.001" size="2.716 2.097 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.975 6.570 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.547 4.526 1.250" size="1.239 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="20.783 4.526 1.250" size="0.857 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="17.702 8.614 1.250" size="1.393 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="20.938 8.614 1.250" size="0.703 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.312 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="21.638 6.570 1.250" size="0.003 2.047 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="16.329 6.570 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.329 6.570 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_09">
      <geom class="vis" group="2" name="floor_room_09" type="box" pos="10.845 9.641 0.001" size="10.845 0.974 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.845 9.641 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.727 8.720 1.250" size="0.677 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="3.762 8.720 1.250" size="1.217 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="7.594 8.720 1.250" size="1.475 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="12.395 8.720 1.250" size="2.186 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="17.409 8.720 1.250" size="1.687 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="20.938 8.720 1.250" size="0.703 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="1.892 10.562 1.250" size="1.842 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="6.746 10.562 1.250" size="1.872 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="11.140 10.562 1.250" size="1.382 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="16.524 10.562 1.250" size="2.862 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="21.083 10.562 1.250" size="0.558 0.003 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 9.641 1.250" size="0.003 0.924 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
      <geom class="vis" group="1" type="box" pos="21.638 9.641 1.250" size="0.003 0.924 1.250" material="paint" rgba="0.970 0.930 0.620 1"/>
    </body>
    <body name="room_10">
      <geom class="vis" group="2" name="floor_room_10" type="box" pos="2.706 12.701 0.001" size="2.706 2.086 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.706 12.701 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="1.892 10.668 1.250" size="1.842 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.118 10.668 1.250" size="0.244 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.847 14.733 1.250" size="0.797 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.073 14.733 1.250" size="1.289 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 12.701 1.250" size="0.003 2.036 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="5.358 12.701 1.250" size="0.003 2.036 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.073 14.716 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.073 14.716 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_11">
      <geom class="vis" group="2" name="floor_room_11" type="box" pos="8.220 12.701 0.001" size="2.808 2.086 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="8.220 12.701 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="7.040 10.668 1.250" size="1.578 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.368 10.668 1.250" size="0.610 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.835 14.733 1.250" size="0.373 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.027 14.733 1.250" size="0.679 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.412 14.733 1.250" size="0.566 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="5.464 12.701 1.250" size="0.003 2.036 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.975 11.684 1.250" size="0.003 1.019 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="10.975 14.289 1.250" size="0.003 0.447 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
    </body>
    <body name="room_12">
      <geom class="vis" group="2" name="floor_room_12" type="box" pos="13.399 12.701 0.001" size="2.371 2.086 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="13.399 12.701 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="11.800 10.668 1.250" size="0.722 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.691 10.668 1.250" size="1.029 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="12.558 14.733 1.250" size="1.480 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.449 14.733 1.250" size="0.271 0.003 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="11.081 11.684 1.250" size="0.003 1.019 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="11.081 14.289 1.250" size="0.003 0.447 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="15.716 12.701 1.250" size="0.003 2.036 1.250" material="paint" rgba="0.870 0.800 0.660 1"/>
      <geom class="vis" group="1" type="box" pos="14.691 10.685 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="14.691 10.685 1.550" size="0.400 0.012 0.300" material="pic_clock"/>
    </body>
    <body name="room_13">
      <geom class="vis" group="2" name="floor_room_13" type="box" pos="18.730 12.701 0.001" size="2.961 2.086 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="18.730 12.701 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="17.602 10.668 1.250" size="1.783 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.083 10.668 1.250" size="0.558 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="17.595 14.733 1.250" size="1.775 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.076 14.733 1.250" size="0.565 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="15.822 12.701 1.250" size="0.003 2.036 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="21.638 12.701 1.250" size="0.003 2.036 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="15.839 12.701 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="15.839 12.701 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
      <geom class="vis" group="1" type="box" pos="21.621 12.701 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.621 12.701 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
    </body>
    <body name="room_14">
      <geom class="vis" group="2" name="floor_room_14" type="box" pos="2.204 16.784 0.001" size="2.204 1.997 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.204 16.784 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.847 14.839 1.250" size="0.797 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.571 14.839 1.250" size="0.787 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="2.204 18.728 1.250" size="2.154 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.355 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 16.784 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="0.070 16.784 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
    </body>
    <body name="room_15">
      <geom class="vis" group="2" name="floor_room_15" type="box" pos="6.301 16.784 0.001" size="1.893 1.997 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.301 16.784 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="5.333 14.839 1.250" size="0.875 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="7.746 14.839 1.250" size="0.398 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="6.301 18.728 1.250" size="1.843 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="4.461 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.141 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="8.124 16.784 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.124 16.784 1.550" size="0.012 0.400 0.300" material="pic_rocket"/>
    </body>
    <body name="room_16">
      <geom class="vis" group="2" name="floor_room_16" type="box" pos="10.544 16.784 0.001" size="2.350 1.997 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="10.544 16.784 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="8.475 14.839 1.250" size="0.231 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="11.345 14.839 1.250" size="1.499 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="10.544 18.728 1.250" size="2.300 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="8.247 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="12.841 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
    </body>
    <body name="room_17">
      <geom class="vis" group="2" name="floor_room_17" type="box" pos="15.240 16.784 0.001" size="2.346 1.997 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.240 16.784 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="13.491 14.839 1.250" size="0.547 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="16.357 14.839 1.250" size="1.179 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="15.240 18.728 1.250" size="2.296 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="12.947 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="17.533 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
    </body>
    <body name="room_18">
      <geom class="vis" group="2" name="floor_room_18" type="box" pos="19.638 16.784 0.001" size="2.053 1.997 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="19.638 16.784 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="18.503 14.839 1.250" size="0.867 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="21.076 14.839 1.250" size="0.565 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="19.638 18.728 1.250" size="2.003 0.003 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="17.639 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="21.638 16.784 1.250" size="0.003 1.947 1.250" material="paint" rgba="0.660 0.800 0.920 1"/>
      <geom class="vis" group="1" type="box" pos="21.621 16.784 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="21.621 16.784 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
      <geom class="vis" group="1" type="box" pos="17.656 16.784 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="17.656 16.784 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="lm_043">
      <geom class="col" group="3" name="lm_043" type="cylinder" pos="3.770 0.300 0.850" size="0.200 0.850" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.770 0.300 0.020" size="0.140 0.020" rgba="0.275 0.275 0.286 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.770 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.770 0.300 1.550" size="0.200 0.150" rgba="0.500 0.500 0.520 1"/>
    </body>
    <body name="lm_044">
      <geom class="col" group="3" name="lm_044" type="box" pos="3.917 3.923 0.450" size="0.450 0.450 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="3.917 3.873 0.210" size="0.450 0.400 0.210" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="3.917 4.273 0.450" size="0.450 0.100 0.450" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="3.547 3.873 0.300" size="0.080 0.400 0.300" rgba="0.400 0.120 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.287 3.873 0.300" size="0.080 0.400 0.300" rgba="0.400 0.120 0.520 1"/>
    </body>
    <body name="lm_045">
      <geom class="col" group="3" name="lm_045" type="cylinder" pos="6.901 0.450 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.901 0.450 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.901 0.450 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.901 0.450 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_046">
      <geom class="col" group="3" name="lm_046" type="box" pos="9.199 1.146 0.450" size="0.325 0.350 0.450" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="9.199 1.146 0.450" size="0.325 0.350 0.450" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_047">
      <geom class="col" group="3" name="lm_047" type="box" pos="9.949 3.008 0.300" size="0.225 0.250 0.300" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="9.949 3.008 0.300" size="0.225 0.250 0.300" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_048">
      <geom class="col" group="3" name="lm_048" type="box" pos="10.174 1.590 0.450" size="0.450 0.450 0.450" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="10.224 1.590 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="9.824 1.590 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="10.224 1.220 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
      <geom class="vis" group="1" type="box" pos="10.224 1.960 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1"/>
    </body>
    <body name="lm_049">
      <geom class="col" group="3" name="lm_049" type="cylinder" pos="10.253 4.173 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.253 4.173 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.253 4.173 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="10.253 4.173 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_050">
      <geom class="col" group="3" name="lm_050" type="box" pos="21.191 1.797 0.300" size="0.400 0.850 0.300" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="21.191 1.797 0.300" size="0.400 0.850 0.300" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_051">
      <geom class="col" group="3" name="lm_051" type="cylinder" pos="19.644 0.400 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.644 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="19.644 0.400 1.000" size="0.300" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.644 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_052">
      <geom class="col" group="3" name="lm_052" type="cylinder" pos="16.371 0.454 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.371 0.454 0.500" size="0.175 0.500" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_053">
      <geom class="col" group="3" name="lm_053" type="box" pos="21.146 4.048 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="21.146 4.048 0.450" size="0.325 0.325 0.450" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_054">
      <geom class="col" group="3" name="lm_054" type="cylinder" pos="0.275 6.893 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 6.893 0.500" size="0.175 0.500" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_055">
      <geom class="col" group="3" name="lm_055" type="box" pos="3.335 5.937 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="box" pos="3.335 5.937 0.500" size="0.250 0.500 0.500" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="3.075 5.937 0.500" size="0.012 0.475 0.015" rgba="0.275 0.275 0.286 1"/>
    </body>
    <body name="lm_056">
      <geom class="col" group="3" name="lm_056" type="cylinder" pos="0.275 5.630 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 5.630 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_057">
      <geom class="col" group="3" name="lm_057" type="cylinder" pos="3.985 5.315 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.985 5.315 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.985 5.315 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.985 5.315 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_058">
      <geom class="col" group="3" name="lm_058" type="cylinder" pos="7.315 5.026 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.315 5.026 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="7.315 5.026 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.315 5.026 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_059">
      <geom class="col" group="3" name="lm_059" type="box" pos="9.775 4.873 0.375" size="0.600 0.300 0.375" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="box" pos="9.775 4.873 0.725" size="0.600 0.300 0.025" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="box" pos="10.355 4.873 0.350" size="0.020 0.270 0.350" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="box" pos="9.195 4.873 0.350" size="0.020 0.270 0.350" rgba="0.539 0.275 0.028 1"/>
    </body>
    <body name="lm_060">
      <geom class="col" group="3" name="lm_060" type="box" pos="8.115 7.639 1.000" size="0.300 0.700 1.000" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="8.115 7.639 1.000" size="0.300 0.700 1.000" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_061">
      <geom class="col" group="3" name="lm_061" type="box" pos="11.364 7.640 1.000" size="0.300 0.700 1.000" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="11.364 7.640 1.000" size="0.300 0.700 1.000" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_062">
      <geom class="col" group="3" name="lm_062" type="cylinder" pos="15.959 6.974 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="15.959 6.974 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.959 6.974 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="15.959 6.974 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_063">
      <geom class="col" group="3" name="lm_063" type="box" pos="14.956 5.023 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="14.956 5.073 0.210" size="0.450 0.400 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="14.956 4.673 0.450" size="0.450 0.100 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="15.326 5.073 0.300" size="0.080 0.400 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="14.586 5.073 0.300" size="0.080 0.400 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_064">
      <geom class="col" group="3" name="lm_064" type="box" pos="16.809 7.648 0.450" size="0.450 0.450 0.450" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="16.859 7.648 0.210" size="0.400 0.450 0.210" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="16.459 7.648 0.450" size="0.100 0.450 0.450" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="16.859 7.278 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="16.859 8.018 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1"/>
    </body>
    <body name="lm_065">
      <geom class="col" group="3" name="lm_065" type="cylinder" pos="21.391 7.960 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 7.960 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 7.960 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 7.960 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_066">
      <geom class="col" group="3" name="lm_066" type="cylinder" pos="21.391 9.374 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 9.374 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 9.374 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 9.374 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_067">
      <geom class="col" group="3" name="lm_067" type="cylinder" pos="12.382 9.067 0.650" size="0.300 0.650" rgba="0.500 0.500 0.520 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.382 9.067 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="12.382 9.067 1.000" size="0.300" rgba="0.500 0.500 0.520 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.382 9.067 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_068">
      <geom class="col" group="3" name="lm_068" type="cylinder" pos="5.011 13.489 0.650" size="0.300 0.650" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="5.011 13.489 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="5.011 13.489 1.000" size="0.300" rgba="0.980 0.500 0.050 1"/>
      <geom class="vis" group="1" type="cylinder" pos="5.011 13.489 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_069">
      <geom class="col" group="3" name="lm_069" type="box" pos="0.350 11.273 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="box" pos="0.350 11.273 0.500" size="0.250 0.500 0.500" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="box" pos="0.610 11.273 0.500" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1"/>
    </body>
    <body name="lm_070">
      <geom class="col" group="3" name="lm_070" type="cylinder" pos="10.753 11.515 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="10.753 11.515 0.500" size="0.175 0.500" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_071">
      <geom class="col" group="3" name="lm_071" type="cylinder" pos="7.220 10.915 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="7.220 10.915 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.220 10.915 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="7.220 10.915 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_072">
      <geom class="col" group="3" name="lm_072" type="cylinder" pos="11.561 10.915 0.850" size="0.200 0.850" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.561 10.915 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.561 10.915 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.561 10.915 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1"/>
    </body>
    <body name="lm_073">
      <geom class="col" group="3" name="lm_073" type="box" pos="15.369 11.699 0.375" size="0.300 0.600 0.375" rgba="0.980 0.550 0.700 0"/>
      <geom class="vis" group="1" type="box" pos="15.369 11.699 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1"/>
      <geom class="vis" group="1" type="box" pos="15.369 12.279 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
      <geom class="vis" group="1" type="box" pos="15.369 11.119 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1"/>
    </body>
    <body name="lm_074">
      <geom class="col" group="3" name="lm_074" type="cylinder" pos="16.464 14.486 0.850" size="0.200 0.850" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="16.464 14.486 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.464 14.486 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="16.464 14.486 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1"/>
    </body>
    <body name="lm_075">
      <geom class="col" group="3" name="lm_075" type="cylinder" pos="21.391 14.065 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 14.065 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 14.065 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="21.391 14.065 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_076">
      <geom class="col" group="3" name="lm_076" type="box" pos="17.077 10.965 0.600" size="0.500 0.250 0.600" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="17.077 10.965 0.600" size="0.500 0.250 0.600" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="17.077 11.225 0.300" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="17.077 11.225 0.600" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="box" pos="17.077 11.225 0.900" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1"/>
    </body>
    <body name="lm_077">
      <geom class="col" group="3" name="lm_077" type="box" pos="2.876 18.381 0.375" size="0.600 0.300 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="2.876 18.381 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="2.296 18.381 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="3.456 18.381 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_078">
      <geom class="col" group="3" name="lm_078" type="box" pos="4.008 16.347 1.000" size="0.300 0.700 1.000" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="4.008 16.347 1.000" size="0.300 0.700 1.000" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_079">
      <geom class="col" group="3" name="lm_079" type="box" pos="0.550 17.156 0.450" size="0.450 0.450 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="0.600 17.156 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="0.200 17.156 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 16.786 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
      <geom class="vis" group="1" type="box" pos="0.600 17.526 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1"/>
    </body>
    <body name="lm_080">
      <geom class="col" group="3" name="lm_080" type="cylinder" pos="6.893 18.381 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="6.893 18.381 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="6.893 18.381 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="6.893 18.381 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_081">
      <geom class="col" group="3" name="lm_081" type="box" pos="4.808 16.108 1.000" size="0.300 0.700 1.000" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="4.808 16.108 1.000" size="0.300 0.700 1.000" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_082">
      <geom class="col" group="3" name="lm_082" type="box" pos="5.026 18.231 0.450" size="0.450 0.450 0.450" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="5.026 18.181 0.210" size="0.450 0.400 0.210" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="5.026 18.581 0.450" size="0.450 0.100 0.450" rgba="0.960 0.960 0.960 1"/>
      <geom class="vis" group="1" type="box" pos="4.656 18.181 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
      <geom class="vis" group="1" type="box" pos="5.396 18.181 0.300" size="0.080 0.400 0.300" rgba="0.768 0.768 0.768 1"/>
    </body>
    <body name="lm_083">
      <geom class="col" group="3" name="lm_083" type="cylinder" pos="11.048 15.086 0.850" size="0.200 0.850" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="cylinder" pos="11.048 15.086 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.048 15.086 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="11.048 15.086 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_084">
      <geom class="col" group="3" name="lm_084" type="cylinder" pos="8.494 16.904 0.850" size="0.200 0.850" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.494 16.904 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.494 16.904 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.494 16.904 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_085">
      <geom class="col" group="3" name="lm_085" type="box" pos="13.294 17.638 1.000" size="0.300 0.700 1.000" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="13.294 17.638 1.000" size="0.300 0.700 1.000" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_086">
      <geom class="col" group="3" name="lm_086" type="box" pos="17.236 17.109 0.600" size="0.250 0.500 0.600" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="17.236 17.109 0.600" size="0.250 0.500 0.600" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="16.976 17.109 0.300" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="16.976 17.109 0.600" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="16.976 17.109 0.900" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_087">
      <geom class="col" group="3" name="lm_087" type="box" pos="21.191 17.486 0.375" size="0.400 0.650 0.375" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="21.191 17.486 0.725" size="0.400 0.650 0.025" rgba="0.120 0.250 0.850 1"/>
      <geom class="vis" group="1" type="box" pos="21.531 18.076 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="20.851 18.076 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="21.531 16.896 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
      <geom class="vis" group="1" type="box" pos="20.851 16.896 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1"/>
    </body>
    <body name="lm_088">
      <geom class="col" group="3" name="lm_088" type="box" pos="18.136 16.487 0.450" size="0.450 0.450 0.450" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="18.186 16.487 0.210" size="0.400 0.450 0.210" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="17.786 16.487 0.450" size="0.100 0.450 0.450" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="18.186 16.117 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
      <geom class="vis" group="1" type="box" pos="18.186 16.857 0.300" size="0.400 0.080 0.300" rgba="0.360 0.216 0.096 1"/>
    </body>
    <body name="lm_089">
      <geom class="col" group="3" name="lm_089" type="box" pos="19.195 18.281 0.375" size="0.650 0.400 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="19.195 18.281 0.725" size="0.650 0.400 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="18.605 18.621 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="18.605 17.941 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="19.785 18.621 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="19.785 17.941 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
