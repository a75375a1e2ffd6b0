<mujoco model="house_0019">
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
    <light name="sun" pos="9.705 5.385 8" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.35 0.35 0.33"/>
    <light name="fill" pos="9.705 5.385 8" dir="-0.3 -0.2 -1" directional="true" castshadow="false" diffuse="0.2 0.2 0.22"/>
    <body name="walls">
      <geom class="vis" group="2" name="ceiling" type="box" pos="9.705 5.385 2.520" size="9.805 5.485 0.020" rgba="0.950 0.950 0.930 1"/>
      <geom class="col" group="3" name="wall_s" type="box" pos="9.705 0.000 1.250" size="9.755 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_n" type="box" pos="9.705 10.769 1.250" size="9.755 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_w" type="box" pos="0.000 5.385 1.250" size="0.050 5.435 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_e" type="box" pos="19.409 5.385 1.250" size="0.050 5.435 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_0" type="box" pos="0.832 4.519 1.250" size="0.882 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_1" type="box" pos="4.750 4.519 1.250" size="2.135 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_2" type="box" pos="12.324 4.519 1.250" size="4.539 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h1_3" type="box" pos="18.611 4.519 1.250" size="0.849 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_0" type="box" pos="0.727 6.469 1.250" size="0.777 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_1" type="box" pos="4.078 6.469 1.250" size="1.674 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_2" type="box" pos="9.077 6.469 1.250" size="2.425 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_3" type="box" pos="14.609 6.469 1.250" size="2.207 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_h2_4" type="box" pos="18.588 6.469 1.250" size="0.872 0.050 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_0" type="box" pos="5.833 0.301 1.250" size="0.050 0.351 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_1_1" type="box" pos="5.833 3.061 1.250" size="0.050 1.509 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v0_2_0" type="box" pos="12.460 2.260 1.250" size="0.050 2.310 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_1_0" type="box" pos="4.003 8.619 1.250" size="0.050 2.200 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_2_0" type="box" pos="8.473 8.619 1.250" size="0.050 2.200 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="col" group="3" name="wall_v2_3_0" type="box" pos="14.064 8.619 1.250" size="0.050 2.200 1.250" rgba="0.900 0.890 0.860 0"/>
      <geom class="vis" group="1" type="box" pos="1.635 4.519 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.695 4.519 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.165 4.519 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.805 4.519 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.865 4.519 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="7.335 4.519 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.782 4.519 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.842 4.519 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.312 4.519 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.424 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="2.484 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="1.954 6.469 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.672 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.732 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="6.202 6.469 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.422 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="12.482 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="11.952 6.469 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="16.736 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.796 6.469 1.050" size="0.040 0.070 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="17.266 6.469 2.300" size="0.570 0.070 0.200" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.833 0.572 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.833 1.632 1.050" size="0.070 0.040 1.050" rgba="0.950 0.950 0.930 1"/>
      <geom class="vis" group="1" type="box" pos="5.833 1.102 2.300" size="0.070 0.570 0.200" rgba="0.950 0.950 0.930 1"/>
    </body>
    <body name="room_00">
      <geom class="vis" group="2" name="floor_room_00" type="box" pos="2.917 2.260 0.001" size="2.917 2.260 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.917 2.260 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="2.917 0.053 1.250" size="2.867 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.822 4.466 1.250" size="0.772 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.259 4.466 1.250" size="1.524 0.003 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 2.260 1.250" size="0.003 2.210 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.780 0.291 1.250" size="0.003 0.241 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="5.780 3.071 1.250" size="0.003 1.399 1.250" material="paint" rgba="0.920 0.580 0.520 1"/>
      <geom class="vis" group="1" type="box" pos="4.259 4.449 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.259 4.449 1.550" size="0.400 0.012 0.300" material="pic_logo"/>
    </body>
    <body name="room_01">
      <geom class="vis" group="2" name="floor_room_01" type="box" pos="9.146 2.260 0.001" size="3.313 2.260 0.001" material="floor_wood" rgba="0.720 0.520 0.340 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.146 2.260 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.146 0.053 1.250" size="3.263 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="6.324 4.466 1.250" size="0.441 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="10.157 4.466 1.250" size="2.252 0.003 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="5.886 0.291 1.250" size="0.003 0.241 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="5.886 3.071 1.250" size="0.003 1.399 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.407 2.260 1.250" size="0.003 2.210 1.250" material="paint" rgba="0.780 0.780 0.780 1"/>
      <geom class="vis" group="1" type="box" pos="12.390 2.260 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.390 2.260 1.550" size="0.012 0.400 0.300" material="pic_clock"/>
      <geom class="vis" group="1" type="box" pos="10.157 4.449 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="10.157 4.449 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_02">
      <geom class="vis" group="2" name="floor_room_02" type="box" pos="15.934 2.260 0.001" size="3.475 2.260 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="15.934 2.260 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.934 0.053 1.250" size="3.425 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="14.626 4.466 1.250" size="2.116 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="18.621 4.466 1.250" size="0.739 0.003 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="12.513 2.260 1.250" size="0.003 2.210 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="19.356 2.260 1.250" size="0.003 2.210 1.250" material="paint" rgba="0.620 0.620 0.400 1"/>
      <geom class="vis" group="1" type="box" pos="12.530 2.260 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="12.530 2.260 1.550" size="0.012 0.400 0.300" material="pic_camera"/>
    </body>
    <body name="room_03">
      <geom class="vis" group="2" name="floor_room_03" type="box" pos="9.705 5.494 0.001" size="9.705 0.975 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="9.705 5.494 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.822 4.572 1.250" size="0.772 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.750 4.572 1.250" size="2.015 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="12.324 4.572 1.250" size="4.419 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.621 4.572 1.250" size="0.739 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.717 6.416 1.250" size="0.667 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="4.078 6.416 1.250" size="1.554 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="9.077 6.416 1.250" size="2.305 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="14.609 6.416 1.250" size="2.087 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="18.598 6.416 1.250" size="0.762 0.003 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 5.494 1.250" size="0.003 0.925 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="19.356 5.494 1.250" size="0.003 0.925 1.250" material="paint" rgba="0.980 0.780 0.640 1"/>
    </body>
    <body name="room_04">
      <geom class="vis" group="2" name="floor_room_04" type="box" pos="2.002 8.619 0.001" size="2.002 2.150 0.001" material="floor_tiles" rgba="0.920 0.920 0.880 1"/>
      <geom class="vis" group="2" type="cylinder" pos="2.002 8.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="0.717 6.522 1.250" size="0.667 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.239 6.522 1.250" size="0.714 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="2.002 10.716 1.250" size="1.952 0.003 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="0.053 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="3.950 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.350 0.640 0.640 1"/>
      <geom class="vis" group="1" type="box" pos="2.002 10.699 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="2.002 10.699 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_05">
      <geom class="vis" group="2" name="floor_room_05" type="box" pos="6.238 8.619 0.001" size="2.235 2.150 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="6.238 8.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="4.843 6.522 1.250" size="0.790 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="7.598 6.522 1.250" size="0.825 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="6.238 10.716 1.250" size="2.185 0.003 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.056 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="8.420 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.680 0.900 0.760 1"/>
      <geom class="vis" group="1" type="box" pos="4.073 8.619 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="4.073 8.619 1.550" size="0.012 0.400 0.300" material="pic_logo"/>
      <geom class="vis" group="1" type="box" pos="7.598 6.539 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="7.598 6.539 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_06">
      <geom class="vis" group="2" name="floor_room_06" type="box" pos="11.268 8.619 0.001" size="2.795 2.150 0.001" material="floor_dark wood" rgba="0.420 0.280 0.180 1"/>
      <geom class="vis" group="2" type="cylinder" pos="11.268 8.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="9.952 6.522 1.250" size="1.429 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="13.268 6.522 1.250" size="0.746 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="11.268 10.716 1.250" size="2.745 0.003 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.526 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="14.011 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.780 0.720 0.900 1"/>
      <geom class="vis" group="1" type="box" pos="8.543 8.619 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="8.543 8.619 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
      <geom class="vis" group="1" type="box" pos="11.268 10.699 1.550" size="0.460 0.010 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="11.268 10.699 1.550" size="0.400 0.012 0.300" material="pic_rocket"/>
    </body>
    <body name="room_07">
      <geom class="vis" group="2" name="floor_room_07" type="box" pos="16.736 8.619 0.001" size="2.673 2.150 0.001" material="floor_carpet" rgba="0.550 0.420 0.600 1"/>
      <geom class="vis" group="2" type="cylinder" pos="16.736 8.619 2.470" size="0.250 0.020" material="lamp"/>
      <geom class="vis" group="1" type="box" pos="15.405 6.522 1.250" size="1.291 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="18.598 6.522 1.250" size="0.762 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="16.736 10.716 1.250" size="2.623 0.003 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="14.117 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.356 8.619 1.250" size="0.003 2.100 1.250" material="paint" rgba="0.960 0.930 0.820 1"/>
      <geom class="vis" group="1" type="box" pos="19.339 8.619 1.550" size="0.010 0.460 0.360" rgba="0.250 0.160 0.080 1"/>
      <geom class="vis" group="1" type="box" pos="19.339 8.619 1.550" size="0.012 0.400 0.300" material="pic_coffee"/>
    </body>
    <body name="lm_019">
      <geom class="col" group="3" name="lm_019" type="cylinder" pos="0.275 2.004 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.275 2.004 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_020">
      <geom class="col" group="3" name="lm_020" type="cylinder" pos="0.371 4.244 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="0.371 4.244 0.500" size="0.175 0.500" rgba="0.500 0.150 0.650 1"/>
    </body>
    <body name="lm_021">
      <geom class="col" group="3" name="lm_021" type="box" pos="2.385 0.425 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="2.385 0.425 0.450" size="0.325 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_022">
      <geom class="col" group="3" name="lm_022" type="box" pos="8.725 0.500 0.375" size="0.650 0.400 0.375" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="8.725 0.500 0.725" size="0.650 0.400 0.025" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="box" pos="9.315 0.160 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="9.315 0.840 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="8.135 0.160 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
      <geom class="vis" group="1" type="box" pos="8.135 0.840 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1"/>
    </body>
    <body name="lm_023">
      <geom class="col" group="3" name="lm_023" type="box" pos="11.051 4.194 0.250" size="0.700 0.225 0.250" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="11.051 4.194 0.250" size="0.700 0.225 0.250" rgba="0.960 0.960 0.960 1"/>
    </body>
    <body name="lm_024">
      <geom class="col" group="3" name="lm_024" type="cylinder" pos="12.060 1.442 0.650" size="0.300 0.650" rgba="0.950 0.850 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.060 1.442 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="12.060 1.442 1.000" size="0.300" rgba="0.950 0.850 0.100 1"/>
      <geom class="vis" group="1" type="cylinder" pos="12.060 1.442 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_025">
      <geom class="col" group="3" name="lm_025" type="box" pos="12.860 1.542 0.600" size="0.300 0.750 0.600" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="box" pos="12.860 1.542 0.600" size="0.300 0.750 0.600" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_026">
      <geom class="col" group="3" name="lm_026" type="cylinder" pos="19.009 1.281 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="19.009 1.281 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="19.009 1.281 1.000" size="0.300" rgba="0.060 0.060 0.060 1"/>
      <geom class="vis" group="1" type="cylinder" pos="19.009 1.281 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_027">
      <geom class="col" group="3" name="lm_027" type="box" pos="15.765 0.325 0.300" size="0.800 0.225 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="15.765 0.325 0.300" size="0.800 0.225 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_028">
      <geom class="col" group="3" name="lm_028" type="cylinder" pos="12.134 4.794 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 0"/>
      <geom class="vis" group="1" type="cylinder" pos="12.134 4.794 0.500" size="0.175 0.500" rgba="0.120 0.620 0.200 1"/>
    </body>
    <body name="lm_029">
      <geom class="col" group="3" name="lm_029" type="cylinder" pos="3.603 8.740 0.650" size="0.300 0.650" rgba="0.500 0.150 0.650 0"/>
      <geom class="vis" group="1" type="cylinder" pos="3.603 8.740 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1"/>
      <geom class="vis" group="1" type="sphere" pos="3.603 8.740 1.000" size="0.300" rgba="0.500 0.150 0.650 1"/>
      <geom class="vis" group="1" type="cylinder" pos="3.603 8.740 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1"/>
    </body>
    <body name="lm_030">
      <geom class="col" group="3" name="lm_030" type="box" pos="1.296 10.344 0.450" size="0.350 0.325 0.450" rgba="0.120 0.250 0.850 0"/>
      <geom class="vis" group="1" type="box" pos="1.296 10.344 0.450" size="0.350 0.325 0.450" rgba="0.120 0.250 0.850 1"/>
    </body>
    <body name="lm_031">
      <geom class="col" group="3" name="lm_031" type="box" pos="3.173 10.269 0.375" size="0.650 0.400 0.375" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="3.173 10.269 0.725" size="0.650 0.400 0.025" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="2.583 10.609 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="2.583 9.929 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="3.763 10.609 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="3.763 9.929 0.350" size="0.030 0.030 0.350" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_032">
      <geom class="col" group="3" name="lm_032" type="cylinder" pos="8.173 8.659 0.850" size="0.200 0.850" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.173 8.659 0.020" size="0.140 0.020" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.173 8.659 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="8.173 8.659 1.550" size="0.200 0.150" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_033">
      <geom class="col" group="3" name="lm_033" type="box" pos="4.353 7.754 0.600" size="0.250 0.500 0.600" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="4.353 7.754 0.600" size="0.250 0.500 0.600" rgba="0.450 0.270 0.120 1"/>
      <geom class="vis" group="1" type="box" pos="4.613 7.754 0.300" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="4.613 7.754 0.600" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
      <geom class="vis" group="1" type="box" pos="4.613 7.754 0.900" size="0.012 0.475 0.015" rgba="0.248 0.149 0.066 1"/>
    </body>
    <body name="lm_034">
      <geom class="col" group="3" name="lm_034" type="cylinder" pos="13.514 10.469 0.850" size="0.200 0.850" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="cylinder" pos="13.514 10.469 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.514 10.469 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1"/>
      <geom class="vis" group="1" type="cylinder" pos="13.514 10.469 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1"/>
    </body>
    <body name="lm_035">
      <geom class="col" group="3" name="lm_035" type="cylinder" pos="8.748 9.019 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.748 9.019 0.500" size="0.175 0.500" rgba="0.980 0.500 0.050 1"/>
    </body>
    <body name="lm_036">
      <geom class="col" group="3" name="lm_036" type="cylinder" pos="8.748 7.773 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 0"/>
      <geom class="vis" group="1" type="cylinder" pos="8.748 7.773 0.500" size="0.175 0.500" rgba="0.060 0.060 0.060 1"/>
    </body>
    <body name="lm_037">
      <geom class="col" group="3" name="lm_037" type="box" pos="19.059 9.368 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 0"/>
      <geom class="vis" group="1" type="box" pos="19.059 9.368 0.600" size="0.250 0.500 0.600" rgba="0.850 0.120 0.100 1"/>
      <geom class="vis" group="1" type="box" pos="18.799 9.368 0.300" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.799 9.368 0.600" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
      <geom class="vis" group="1" type="box" pos="18.799 9.368 0.900" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1"/>
    </body>
    <body name="lm_038">
      <geom class="col" group="3" name="lm_038" type="box" pos="14.389 9.539 0.300" size="0.225 0.250 0.300" rgba="0.450 0.270 0.120 0"/>
      <geom class="vis" group="1" type="box" pos="14.389 9.539 0.300" size="0.225 0.250 0.300" rgba="0.450 0.270 0.120 1"/>
    </body>
    <body name="lm_039">
      <geom class="col" group="3" name="lm_039" type="box" pos="15.588 10.444 0.300" size="0.250 0.225 0.300" rgba="0.960 0.960 0.960 0"/>
      <geom class="vis" group="1" type="box" pos="15.588 10.444 0.300" size="0.250 0.225 0.300" rgba="0.960 0.960 0.960 1"/>
    </body>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
  </worldbody>
</mujoco>
