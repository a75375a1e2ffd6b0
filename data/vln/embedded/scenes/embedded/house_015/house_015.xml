<mujoco model="house_015">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.847 5.961 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.847 5.961 0" size="7.847 7.961 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.847 5.961 2.520" size="5.947 6.061 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.958 1.980 0.001" size="1.958 1.980 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="5.819 1.980 0.001" size="1.903 1.980 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="9.708 1.980 0.001" size="1.987 1.980 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.958 5.819 0.001" size="1.958 1.858 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="5.819 5.819 0.001" size="1.903 1.858 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="9.708 5.819 0.001" size="1.987 1.858 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="1.958 9.799 0.001" size="1.958 2.122 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="5.819 9.799 0.001" size="1.903 2.122 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="9.708 9.799 0.001" size="1.987 2.122 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.847 0.000 1.250" size="5.897 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.847 11.921 1.250" size="5.897 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.961 1.250" size="0.050 6.011 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="11.695 5.961 1.250" size="0.050 6.011 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.915 0.448 1.250" size="0.050 0.498 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.915 2.928 1.250" size="0.050 1.083 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.722 1.060 1.250" size="0.050 1.110 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="7.722 3.541 1.250" size="0.050 0.470 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.915 4.925 1.250" size="0.050 1.015 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.915 7.283 1.250" size="0.050 0.444 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.722 5.819 1.250" size="0.050 1.908 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="3.915 8.377 1.250" size="0.050 0.750 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="3.915 10.999 1.250" size="0.050 0.972 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="7.722 8.659 1.250" size="0.050 1.032 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="7.722 11.281 1.250" size="0.050 0.690 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.528 3.960 1.250" size="0.578 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.986 3.960 1.250" size="0.979 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="5.819 3.960 1.250" size="1.953 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.949 3.960 1.250" size="1.277 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.436 3.960 1.250" size="0.309 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.968 7.677 1.250" size="1.018 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.426 7.677 1.250" size="0.540 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="5.819 7.677 1.250" size="1.953 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="8.553 7.677 1.250" size="0.882 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_1" type="box" pos="11.040 7.677 1.250" size="0.705 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="purple barrel" type="cylinder" pos="1.598 0.450 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="purple barrel/0" type="cylinder" pos="1.598 0.450 0.450" size="0.350 0.450" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple barrel/1" type="cylinder" pos="1.598 0.450 0.150" size="0.360 0.025" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple barrel/2" type="cylinder" pos="1.598 0.450 0.750" size="0.360 0.025" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red barrel" type="cylinder" pos="4.569 3.510 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="red barrel/0" type="cylinder" pos="4.569 3.510 0.450" size="0.350 0.450" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red barrel/1" type="cylinder" pos="4.569 3.510 0.150" size="0.360 0.025" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red barrel/2" type="cylinder" pos="4.569 3.510 0.750" size="0.360 0.025" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black cabinet" type="box" pos="7.372 0.774 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="black cabinet/0" type="box" pos="7.372 0.774 0.500" size="0.250 0.500 0.500" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black cabinet/1" type="box" pos="7.112 0.774 0.500" size="0.012 0.475 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink fridge" type="box" pos="5.793 0.450 0.900" size="0.400 0.350 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="pink fridge/0" type="box" pos="5.793 0.450 0.900" size="0.400 0.350 0.900" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink fridge/1" type="box" pos="5.793 0.810 0.900" size="0.380 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa" type="box" pos="9.704 0.525 0.400" size="0.950 0.425 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="purple sofa/0" type="box" pos="9.704 0.575 0.210" size="0.950 0.375 0.210" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa/1" type="box" pos="9.704 0.200 0.400" size="0.950 0.100 0.400" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa/2" type="box" pos="10.574 0.575 0.300" size="0.080 0.375 0.300" rgba="0.400 0.120 0.520 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple sofa/3" type="box" pos="8.834 0.575 0.300" size="0.080 0.375 0.300" rgba="0.400 0.120 0.520 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair" type="box" pos="0.550 6.654 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="white armchair/0" type="box" pos="0.600 6.654 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/1" type="box" pos="0.200 6.654 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/2" type="box" pos="0.600 6.284 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/3" type="box" pos="0.600 7.024 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple armchair" type="box" pos="7.172 4.947 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="purple armchair/0" type="box" pos="7.122 4.947 0.210" size="0.400 0.450 0.210" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple armchair/1" type="box" pos="7.522 4.947 0.450" size="0.100 0.450 0.450" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple armchair/2" type="box" pos="7.122 5.317 0.300" size="0.400 0.080 0.300" rgba="0.400 0.120 0.520 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple armchair/3" type="box" pos="7.122 4.577 0.300" size="0.400 0.080 0.300" rgba="0.400 0.120 0.520 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue barrel" type="cylinder" pos="7.272 6.948 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="blue barrel/0" type="cylinder" pos="7.272 6.948 0.450" size="0.350 0.450" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue barrel/1" type="cylinder" pos="7.272 6.948 0.150" size="0.360 0.025" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue barrel/2" type="cylinder" pos="7.272 6.948 0.750" size="0.360 0.025" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf" type="box" pos="4.726 4.260 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="purple bookshelf/0" type="box" pos="4.726 4.260 0.950" size="0.600 0.200 0.950" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/1" type="box" pos="4.726 4.470 0.380" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/2" type="box" pos="4.726 4.470 0.760" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/3" type="box" pos="4.726 4.470 1.140" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/4" type="box" pos="4.726 4.470 1.520" size="0.570 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk" type="box" pos="8.122 5.042 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink desk/0" type="box" pos="8.122 5.042 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/1" type="box" pos="8.122 4.462 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/2" type="box" pos="8.122 5.622 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow fridge" type="box" pos="11.245 5.706 0.900" size="0.350 0.400 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="yellow fridge/0" type="box" pos="11.245 5.706 0.900" size="0.350 0.400 0.900" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow fridge/1" type="box" pos="10.885 5.706 0.900" size="0.012 0.380 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant" type="cylinder" pos="1.263 11.521 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="blue plant/0" type="cylinder" pos="1.263 11.521 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant/1" type="sphere" pos="1.263 11.521 1.000" size="0.300" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant/2" type="cylinder" pos="1.263 11.521 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser" type="box" pos="3.183 11.571 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="blue dresser/0" type="box" pos="3.183 11.571 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/1" type="box" pos="3.183 11.311 0.300" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/2" type="box" pos="3.183 11.311 0.600" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/3" type="box" pos="3.183 11.311 0.900" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf" type="box" pos="0.300 9.212 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="white bookshelf/0" type="box" pos="0.300 9.212 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/1" type="box" pos="0.510 9.212 0.380" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/2" type="box" pos="0.510 9.212 0.760" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/3" type="box" pos="0.510 9.212 1.140" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/4" type="box" pos="0.510 9.212 1.520" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair" type="box" pos="6.206 8.227 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="red armchair/0" type="box" pos="6.206 8.277 0.210" size="0.450 0.400 0.210" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/1" type="box" pos="6.206 7.877 0.450" size="0.450 0.100 0.450" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/2" type="box" pos="6.576 8.277 0.300" size="0.080 0.400 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/3" type="box" pos="5.836 8.277 0.300" size="0.080 0.400 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white plant" type="cylinder" pos="11.295 10.560 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="white plant/0" type="cylinder" pos="11.295 10.560 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white plant/1" type="sphere" pos="11.295 10.560 1.000" size="0.300" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white plant/2" type="cylinder" pos="11.295 10.560 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser" type="box" pos="9.544 11.571 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="red dresser/0" type="box" pos="9.544 11.571 0.600" size="0.500 0.250 0.600" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser/1" type="box" pos="9.544 11.311 0.300" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser/2" type="box" pos="9.544 11.311 0.600" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser/3" type="box" pos="9.544 11.311 0.900" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
