<mujoco model="house_010">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="6.434 6.466 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="6.434 6.466 0" size="8.434 8.466 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="6.434 6.466 2.520" size="6.534 6.566 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="2.222 2.245 0.001" size="2.222 2.245 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="6.456 2.245 0.001" size="2.013 2.245 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="10.669 2.245 0.001" size="2.199 2.245 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="2.222 6.689 0.001" size="2.222 2.199 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="6.456 6.689 0.001" size="2.013 2.199 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="10.669 6.689 0.001" size="2.199 2.199 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="2.222 10.910 0.001" size="2.222 2.021 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="6.456 10.910 0.001" size="2.013 2.021 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="10.669 10.910 0.001" size="2.199 2.021 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="6.434 0.000 1.250" size="6.484 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="6.434 12.931 1.250" size="6.484 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 6.466 1.250" size="0.050 6.516 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="12.868 6.466 1.250" size="0.050 6.516 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.444 2.245 1.250" size="0.050 2.295 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="8.469 2.245 1.250" size="0.050 2.295 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.444 5.319 1.250" size="0.050 0.879 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="4.444 8.018 1.250" size="0.050 0.920 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="8.469 5.861 1.250" size="0.050 1.421 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="8.469 8.560 1.250" size="0.050 0.378 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="4.444 9.716 1.250" size="0.050 0.878 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="4.444 12.238 1.250" size="0.050 0.743 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="8.469 9.324 1.250" size="0.050 0.486 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="8.469 11.846 1.250" size="0.050 1.135 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.754 4.489 1.250" size="0.804 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.476 4.489 1.250" size="1.018 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.791 4.489 1.250" size="0.398 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="7.304 4.489 1.250" size="1.215 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="9.205 4.489 1.250" size="0.786 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.905 4.489 1.250" size="1.013 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="1.041 8.888 1.250" size="1.091 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.762 8.888 1.250" size="0.731 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="5.063 8.888 1.250" size="0.670 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="7.576 8.888 1.250" size="0.943 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="9.506 8.888 1.250" size="1.087 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_1" type="box" pos="12.205 8.888 1.250" size="0.713 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="yellow lamp" type="cylinder" pos="0.300 1.513 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="yellow lamp/0" type="cylinder" pos="0.300 1.513 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/1" type="cylinder" pos="0.300 1.513 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/2" type="cylinder" pos="0.300 1.513 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black lamp" type="cylinder" pos="0.370 4.189 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="black lamp/0" type="cylinder" pos="0.370 4.189 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black lamp/1" type="cylinder" pos="0.370 4.189 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black lamp/2" type="cylinder" pos="0.370 4.189 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed" type="box" pos="5.294 2.106 0.300" size="0.750 1.000 0.300" rgba="0 0 0 0" group="3"/>
    <geom name="white bed/0" type="box" pos="5.344 2.106 0.220" size="0.700 1.000 0.220" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed/1" type="box" pos="4.584 2.106 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed/2" type="box" pos="4.844 2.106 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser" type="box" pos="11.814 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="red dresser/0" type="box" pos="11.814 0.350 0.600" size="0.500 0.250 0.600" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser/1" type="box" pos="11.814 0.610 0.300" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser/2" type="box" pos="11.814 0.610 0.600" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red dresser/3" type="box" pos="11.814 0.610 0.900" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf" type="box" pos="0.300 7.807 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="yellow bookshelf/0" type="box" pos="0.300 7.807 0.950" size="0.200 0.600 0.950" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/1" type="box" pos="0.510 7.807 0.380" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/2" type="box" pos="0.510 7.807 0.760" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/3" type="box" pos="0.510 7.807 1.140" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/4" type="box" pos="0.510 7.807 1.520" size="0.012 0.570 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel" type="cylinder" pos="8.019 5.839 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="white barrel/0" type="cylinder" pos="8.019 5.839 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel/1" type="cylinder" pos="8.019 5.839 0.150" size="0.360 0.025" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel/2" type="cylinder" pos="8.019 5.839 0.750" size="0.360 0.025" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow armchair" type="box" pos="12.318 5.760 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="yellow armchair/0" type="box" pos="12.268 5.760 0.210" size="0.400 0.450 0.210" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow armchair/1" type="box" pos="12.668 5.760 0.450" size="0.100 0.450 0.450" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow armchair/2" type="box" pos="12.268 6.130 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow armchair/3" type="box" pos="12.268 5.390 0.300" size="0.400 0.080 0.300" rgba="0.760 0.680 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf" type="box" pos="8.769 5.591 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="red bookshelf/0" type="box" pos="8.769 5.591 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/1" type="box" pos="8.979 5.591 0.380" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/2" type="box" pos="8.979 5.591 0.760" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/3" type="box" pos="8.979 5.591 1.140" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/4" type="box" pos="8.979 5.591 1.520" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf" type="box" pos="3.414 12.631 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="green bookshelf/0" type="box" pos="3.414 12.631 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/1" type="box" pos="3.414 12.421 0.380" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/2" type="box" pos="3.414 12.421 0.760" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/3" type="box" pos="3.414 12.421 1.140" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/4" type="box" pos="3.414 12.421 1.520" size="0.570 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white sofa" type="box" pos="0.525 10.285 0.400" size="0.425 0.950 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="white sofa/0" type="box" pos="0.575 10.285 0.210" size="0.375 0.950 0.210" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white sofa/1" type="box" pos="0.200 10.285 0.400" size="0.100 0.950 0.400" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white sofa/2" type="box" pos="0.575 9.415 0.300" size="0.375 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white sofa/3" type="box" pos="0.575 11.155 0.300" size="0.375 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser" type="box" pos="0.891 12.581 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="pink dresser/0" type="box" pos="0.891 12.581 0.600" size="0.500 0.250 0.600" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser/1" type="box" pos="0.891 12.321 0.300" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser/2" type="box" pos="0.891 12.321 0.600" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser/3" type="box" pos="0.891 12.321 0.900" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black barrel" type="cylinder" pos="8.019 12.129 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="black barrel/0" type="cylinder" pos="8.019 12.129 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black barrel/1" type="cylinder" pos="8.019 12.129 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black barrel/2" type="cylinder" pos="8.019 12.129 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser" type="box" pos="11.355 12.581 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="yellow dresser/0" type="box" pos="11.355 12.581 0.600" size="0.500 0.250 0.600" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/1" type="box" pos="11.355 12.321 0.300" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/2" type="box" pos="11.355 12.321 0.600" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/3" type="box" pos="11.355 12.321 0.900" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
