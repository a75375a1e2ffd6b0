<mujoco model="house_002">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="3.639 6.019 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="3.639 6.019 0" size="5.639 8.019 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="3.639 6.019 2.520" size="3.739 6.119 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="2.066 2.024 0.001" size="2.066 2.024 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="5.704 2.024 0.001" size="1.573 2.024 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="2.066 5.856 0.001" size="2.066 1.808 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="5.704 5.856 0.001" size="1.573 1.808 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="2.066 9.851 0.001" size="2.066 2.187 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.704 9.851 0.001" size="1.573 2.187 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="3.639 0.000 1.250" size="3.689 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="3.639 12.039 1.250" size="3.689 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 6.019 1.250" size="0.050 6.069 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="7.277 6.019 1.250" size="0.050 6.069 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.131 0.650 1.250" size="0.050 0.700 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="4.131 3.174 1.250" size="0.050 0.924 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.131 4.535 1.250" size="0.050 0.537 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="4.131 6.843 1.250" size="0.050 0.871 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="4.131 8.721 1.250" size="0.050 1.107 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="4.131 11.408 1.250" size="0.050 0.680 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="2.066 4.048 1.250" size="2.116 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.517 4.048 1.250" size="0.436 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.590 4.048 1.250" size="0.737 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.944 7.664 1.250" size="0.994 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.510 7.664 1.250" size="0.671 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="5.704 7.664 1.250" size="1.623 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="yellow dresser" type="box" pos="2.223 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="yellow dresser/0" type="box" pos="2.223 0.350 0.600" size="0.500 0.250 0.600" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/1" type="box" pos="2.223 0.610 0.300" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/2" type="box" pos="2.223 0.610 0.600" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/3" type="box" pos="2.223 0.610 0.900" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf" type="box" pos="6.977 1.607 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="white bookshelf/0" type="box" pos="6.977 1.607 0.950" size="0.200 0.600 0.950" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/1" type="box" pos="6.767 1.607 0.380" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/2" type="box" pos="6.767 1.607 0.760" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/3" type="box" pos="6.767 1.607 1.140" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/4" type="box" pos="6.767 1.607 1.520" size="0.012 0.570 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink barrel" type="cylinder" pos="0.598 7.214 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="pink barrel/0" type="cylinder" pos="0.598 7.214 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink barrel/1" type="cylinder" pos="0.598 7.214 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink barrel/2" type="cylinder" pos="0.598 7.214 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink plant" type="cylinder" pos="1.305 4.448 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="pink plant/0" type="cylinder" pos="1.305 4.448 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink plant/1" type="sphere" pos="1.305 4.448 1.000" size="0.300" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink plant/2" type="cylinder" pos="1.305 4.448 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed" type="box" pos="6.427 6.389 0.300" size="0.750 1.000 0.300" rgba="0 0 0 0" group="3"/>
    <geom name="white bed/0" type="box" pos="6.377 6.389 0.220" size="0.700 1.000 0.220" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed/1" type="box" pos="7.137 6.389 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed/2" type="box" pos="6.877 6.389 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf" type="box" pos="0.300 10.912 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="red bookshelf/0" type="box" pos="0.300 10.912 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/1" type="box" pos="0.510 10.912 0.380" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/2" type="box" pos="0.510 10.912 0.760" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/3" type="box" pos="0.510 10.912 1.140" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/4" type="box" pos="0.510 10.912 1.520" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair" type="box" pos="2.356 11.489 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="red armchair/0" type="box" pos="2.356 11.439 0.210" size="0.450 0.400 0.210" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/1" type="box" pos="2.356 11.839 0.450" size="0.450 0.100 0.450" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/2" type="box" pos="1.986 11.439 0.300" size="0.080 0.400 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/3" type="box" pos="2.726 11.439 0.300" size="0.080 0.400 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue table" type="box" pos="5.076 8.164 0.375" size="0.650 0.400 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="blue table/0" type="box" pos="5.076 8.164 0.725" size="0.650 0.400 0.025" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue table/1" type="box" pos="5.666 7.824 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue table/2" type="box" pos="5.666 8.504 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue table/3" type="box" pos="4.486 7.824 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue table/4" type="box" pos="4.486 8.504 0.350" size="0.030 0.030 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink armchair" type="box" pos="6.727 10.893 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="pink armchair/0" type="box" pos="6.677 10.893 0.210" size="0.400 0.450 0.210" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink armchair/1" type="box" pos="7.077 10.893 0.450" size="0.100 0.450 0.450" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink armchair/2" type="box" pos="6.677 11.263 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink armchair/3" type="box" pos="6.677 10.523 0.300" size="0.400 0.080 0.300" rgba="0.784 0.440 0.560 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
