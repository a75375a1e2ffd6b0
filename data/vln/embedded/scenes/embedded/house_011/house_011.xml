<mujoco model="house_011">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.474 5.880 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.474 5.880 0" size="7.474 7.880 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.474 5.880 2.520" size="5.574 5.980 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="1.702 1.696 0.001" size="1.702 1.696 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="5.003 1.696 0.001" size="1.598 1.696 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="8.775 1.696 0.001" size="2.173 1.696 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="1.702 5.640 0.001" size="1.702 2.247 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="5.003 5.640 0.001" size="1.598 2.247 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="8.775 5.640 0.001" size="2.173 2.247 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.702 9.823 0.001" size="1.702 1.936 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="5.003 9.823 0.001" size="1.598 1.936 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="8.775 9.823 0.001" size="2.173 1.936 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.474 0.000 1.250" size="5.524 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.474 11.759 1.250" size="5.524 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.880 1.250" size="0.050 5.930 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.948 5.880 1.250" size="0.050 5.930 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.405 0.528 1.250" size="0.050 0.578 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.405 2.724 1.250" size="0.050 0.718 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="6.602 1.696 1.250" size="0.050 1.746 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.405 4.205 1.250" size="0.050 0.862 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.405 6.952 1.250" size="0.050 0.985 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="6.602 4.786 1.250" size="0.050 1.444 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="6.602 7.534 1.250" size="0.050 0.403 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="3.405 9.823 1.250" size="0.050 1.986 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="6.602 8.957 1.250" size="0.050 1.120 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="6.602 11.393 1.250" size="0.050 0.416 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="1.702 3.392 1.250" size="1.752 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="3.935 3.392 1.250" size="0.580 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.034 3.392 1.250" size="0.618 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="7.868 3.392 1.250" size="1.317 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="10.542 3.392 1.250" size="0.456 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.918 7.887 1.250" size="0.968 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.120 7.887 1.250" size="0.335 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="4.166 7.887 1.250" size="0.811 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="6.264 7.887 1.250" size="0.387 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="8.775 7.887 1.250" size="2.223 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="red desk" type="box" pos="0.937 2.992 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="red desk/0" type="box" pos="0.937 2.992 0.725" size="0.600 0.300 0.025" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red desk/1" type="box" pos="0.357 2.992 0.350" size="0.020 0.270 0.350" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red desk/2" type="box" pos="1.517 2.992 0.350" size="0.020 0.270 0.350" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white fridge" type="box" pos="0.450 1.341 0.900" size="0.350 0.400 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="white fridge/0" type="box" pos="0.450 1.341 0.900" size="0.350 0.400 0.900" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white fridge/1" type="box" pos="0.810 1.341 0.900" size="0.012 0.380 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk" type="box" pos="6.202 1.476 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink desk/0" type="box" pos="6.202 1.476 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/1" type="box" pos="6.202 2.056 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/2" type="box" pos="6.202 0.896 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue fridge" type="box" pos="7.264 0.450 0.900" size="0.400 0.350 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="blue fridge/0" type="box" pos="7.264 0.450 0.900" size="0.400 0.350 0.900" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue fridge/1" type="box" pos="7.264 0.810 0.900" size="0.380 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf" type="box" pos="0.300 5.794 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="blue bookshelf/0" type="box" pos="0.300 5.794 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/1" type="box" pos="0.510 5.794 0.380" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/2" type="box" pos="0.510 5.794 0.760" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/3" type="box" pos="0.510 5.794 1.140" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/4" type="box" pos="0.510 5.794 1.520" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green desk" type="box" pos="2.293 3.792 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="green desk/0" type="box" pos="2.293 3.792 0.725" size="0.600 0.300 0.025" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green desk/1" type="box" pos="2.873 3.792 0.350" size="0.020 0.270 0.350" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green desk/2" type="box" pos="1.713 3.792 0.350" size="0.020 0.270 0.350" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white plant" type="cylinder" pos="7.002 4.368 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="white plant/0" type="cylinder" pos="7.002 4.368 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white plant/1" type="sphere" pos="7.002 4.368 1.000" size="0.300" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white plant/2" type="cylinder" pos="7.002 4.368 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa" type="box" pos="9.082 7.362 0.400" size="0.950 0.425 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="purple sofa/0" type="box" pos="9.082 7.312 0.210" size="0.950 0.375 0.210" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa/1" type="box" pos="9.082 7.687 0.400" size="0.950 0.100 0.400" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa/2" type="box" pos="8.212 7.312 0.300" size="0.080 0.375 0.300" rgba="0.400 0.120 0.520 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa/3" type="box" pos="9.952 7.312 0.300" size="0.080 0.375 0.300" rgba="0.400 0.120 0.520 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp" type="cylinder" pos="0.395 11.459 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="orange lamp/0" type="cylinder" pos="0.395 11.459 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/1" type="cylinder" pos="0.395 11.459 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/2" type="cylinder" pos="0.395 11.459 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green armchair" type="box" pos="4.323 11.209 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="green armchair/0" type="box" pos="4.323 11.159 0.210" size="0.450 0.400 0.210" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green armchair/1" type="box" pos="4.323 11.559 0.450" size="0.450 0.100 0.450" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green armchair/2" type="box" pos="3.953 11.159 0.300" size="0.080 0.400 0.300" rgba="0.096 0.496 0.160 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green armchair/3" type="box" pos="4.693 11.159 0.300" size="0.080 0.400 0.300" rgba="0.096 0.496 0.160 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk" type="box" pos="9.857 8.287 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="blue desk/0" type="box" pos="9.857 8.287 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/1" type="box" pos="10.437 8.287 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/2" type="box" pos="9.277 8.287 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf" type="box" pos="9.157 11.459 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="green bookshelf/0" type="box" pos="9.157 11.459 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/1" type="box" pos="9.157 11.249 0.380" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/2" type="box" pos="9.157 11.249 0.760" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/3" type="box" pos="9.157 11.249 1.140" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/4" type="box" pos="9.157 11.249 1.520" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
