<mujoco model="house_008">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.760 3.055 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.760 3.055 0" size="7.760 5.055 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.760 3.055 2.520" size="5.860 3.155 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="1.776 1.532 0.001" size="1.776 1.532 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.366 1.532 0.001" size="1.815 1.532 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="9.350 1.532 0.001" size="2.169 1.532 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="1.776 4.587 0.001" size="1.776 1.524 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="5.366 4.587 0.001" size="1.815 1.524 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="9.350 4.587 0.001" size="2.169 1.524 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.760 0.000 1.250" size="5.810 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.760 6.111 1.250" size="5.810 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 3.055 1.250" size="0.050 3.105 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="11.520 3.055 1.250" size="0.050 3.105 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.552 1.532 1.250" size="0.050 1.582 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.181 1.532 1.250" size="0.050 1.582 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.552 3.431 1.250" size="0.050 0.418 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.552 5.455 1.250" size="0.050 0.706 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.181 3.485 1.250" size="0.050 0.472 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="7.181 5.509 1.250" size="0.050 0.652 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.562 3.063 1.250" size="0.612 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.838 3.063 1.250" size="0.764 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.594 3.063 1.250" size="1.092 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.909 3.063 1.250" size="0.322 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.587 3.063 1.250" size="1.456 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.257 3.063 1.250" size="0.313 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="green barrel" type="cylinder" pos="0.721 0.450 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="green barrel/0" type="cylinder" pos="0.721 0.450 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green barrel/1" type="cylinder" pos="0.721 0.450 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green barrel/2" type="cylinder" pos="0.721 0.450 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green desk" type="box" pos="6.404 0.400 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="green desk/0" type="box" pos="6.404 0.400 0.725" size="0.600 0.300 0.025" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green desk/1" type="box" pos="6.984 0.400 0.350" size="0.020 0.270 0.350" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green desk/2" type="box" pos="5.824 0.400 0.350" size="0.020 0.270 0.350" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange table" type="box" pos="4.052 1.164 0.375" size="0.400 0.650 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="orange table/0" type="box" pos="4.052 1.164 0.725" size="0.400 0.650 0.025" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange table/1" type="box" pos="3.712 0.574 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange table/2" type="box" pos="4.392 0.574 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange table/3" type="box" pos="3.712 1.754 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange table/4" type="box" pos="4.392 1.754 0.350" size="0.030 0.030 0.350" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair" type="box" pos="7.731 1.268 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="white armchair/0" type="box" pos="7.781 1.268 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/1" type="box" pos="7.381 1.268 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/2" type="box" pos="7.781 0.898 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/3" type="box" pos="7.781 1.638 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair" type="box" pos="10.970 1.063 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="black armchair/0" type="box" pos="10.920 1.063 0.210" size="0.400 0.450 0.210" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair/1" type="box" pos="11.320 1.063 0.450" size="0.100 0.450 0.450" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair/2" type="box" pos="10.920 1.433 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair/3" type="box" pos="10.920 0.693 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink bookshelf" type="box" pos="2.625 5.811 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="pink bookshelf/0" type="box" pos="2.625 5.811 0.950" size="0.600 0.200 0.950" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink bookshelf/1" type="box" pos="2.625 5.601 0.380" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink bookshelf/2" type="box" pos="2.625 5.601 0.760" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink bookshelf/3" type="box" pos="2.625 5.601 1.140" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink bookshelf/4" type="box" pos="2.625 5.601 1.520" size="0.570 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green cabinet" type="box" pos="9.459 5.761 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="green cabinet/0" type="box" pos="9.459 5.761 0.500" size="0.500 0.250 0.500" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green cabinet/1" type="box" pos="9.459 5.501 0.500" size="0.475 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
