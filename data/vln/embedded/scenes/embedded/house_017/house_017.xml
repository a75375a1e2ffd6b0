<mujoco model="house_017">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.484 6.041 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.484 6.041 0" size="7.484 8.041 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.484 6.041 2.520" size="5.584 6.141 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="2.013 2.071 0.001" size="2.013 2.071 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.928 2.071 0.001" size="1.902 2.071 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="9.398 2.071 0.001" size="1.569 2.071 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="2.013 6.309 0.001" size="2.013 2.168 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="5.928 6.309 0.001" size="1.902 2.168 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="9.398 6.309 0.001" size="1.569 2.168 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="2.013 10.280 0.001" size="2.013 1.803 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="5.928 10.280 0.001" size="1.902 1.803 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="9.398 10.280 0.001" size="1.569 1.803 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.484 0.000 1.250" size="5.534 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.484 12.083 1.250" size="5.534 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 6.041 1.250" size="0.050 6.091 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.967 6.041 1.250" size="0.050 6.091 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.026 0.659 1.250" size="0.050 0.709 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="4.026 3.230 1.250" size="0.050 0.962 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.829 2.071 1.250" size="0.050 2.121 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.026 4.651 1.250" size="0.050 0.559 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="4.026 7.319 1.250" size="0.050 1.209 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.829 6.309 1.250" size="0.050 2.218 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="4.026 8.777 1.250" size="0.050 0.350 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="4.026 11.080 1.250" size="0.050 1.053 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="7.829 9.233 1.250" size="0.050 0.806 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="7.829 11.536 1.250" size="0.050 0.597 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.633 4.142 1.250" size="0.683 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.146 4.142 1.250" size="0.930 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="5.928 4.142 1.250" size="1.952 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.121 4.142 1.250" size="0.342 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="10.190 4.142 1.250" size="0.827 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="2.013 8.477 1.250" size="2.063 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="4.882 8.477 1.250" size="0.906 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="7.284 8.477 1.250" size="0.596 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="8.156 8.477 1.250" size="0.376 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_1" type="box" pos="10.225 8.477 1.250" size="0.793 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="yellow fridge" type="box" pos="2.190 0.450 0.900" size="0.400 0.350 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="yellow fridge/0" type="box" pos="2.190 0.450 0.900" size="0.400 0.350 0.900" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow fridge/1" type="box" pos="2.190 0.810 0.900" size="0.380 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa" type="box" pos="0.525 1.540 0.400" size="0.425 0.950 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="black sofa/0" type="box" pos="0.575 1.540 0.210" size="0.375 0.950 0.210" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa/1" type="box" pos="0.200 1.540 0.400" size="0.100 0.950 0.400" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa/2" type="box" pos="0.575 0.670 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa/3" type="box" pos="0.575 2.410 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green lamp" type="cylinder" pos="6.648 0.300 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="green lamp/0" type="cylinder" pos="6.648 0.300 0.020" size="0.140 0.020" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green lamp/1" type="cylinder" pos="6.648 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green lamp/2" type="cylinder" pos="6.648 0.300 1.550" size="0.200 0.150" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser" type="box" pos="10.617 1.480 0.600" size="0.250 0.500 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="white dresser/0" type="box" pos="10.617 1.480 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/1" type="box" pos="10.357 1.480 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/2" type="box" pos="10.357 1.480 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/3" type="box" pos="10.357 1.480 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white cabinet" type="box" pos="8.872 0.350 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="white cabinet/0" type="box" pos="8.872 0.350 0.500" size="0.500 0.250 0.500" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white cabinet/1" type="box" pos="8.872 0.610 0.500" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white lamp" type="cylinder" pos="3.726 7.500 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="white lamp/0" type="cylinder" pos="3.726 7.500 0.020" size="0.140 0.020" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white lamp/1" type="cylinder" pos="3.726 7.500 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white lamp/2" type="cylinder" pos="3.726 7.500 1.550" size="0.200 0.150" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow barrel" type="cylinder" pos="7.379 6.124 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="yellow barrel/0" type="cylinder" pos="7.379 6.124 0.450" size="0.350 0.450" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow barrel/1" type="cylinder" pos="7.379 6.124 0.150" size="0.360 0.025" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow barrel/2" type="cylinder" pos="7.379 6.124 0.750" size="0.360 0.025" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser" type="box" pos="4.376 7.596 0.600" size="0.250 0.500 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="purple dresser/0" type="box" pos="4.376 7.596 0.600" size="0.250 0.500 0.600" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser/1" type="box" pos="4.636 7.596 0.300" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser/2" type="box" pos="4.636 7.596 0.600" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser/3" type="box" pos="4.636 7.596 0.900" size="0.012 0.475 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant" type="cylinder" pos="6.388 4.542 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="purple plant/0" type="cylinder" pos="6.388 4.542 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant/1" type="sphere" pos="6.388 4.542 1.000" size="0.300" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant/2" type="cylinder" pos="6.388 4.542 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp" type="cylinder" pos="10.667 5.284 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="purple lamp/0" type="cylinder" pos="10.667 5.284 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp/1" type="cylinder" pos="10.667 5.284 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp/2" type="cylinder" pos="10.667 5.284 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink plant" type="cylinder" pos="8.229 5.891 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="pink plant/0" type="cylinder" pos="8.229 5.891 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink plant/1" type="sphere" pos="8.229 5.891 1.000" size="0.300" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink plant/2" type="cylinder" pos="8.229 5.891 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green plant" type="cylinder" pos="3.294 11.683 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="green plant/0" type="cylinder" pos="3.294 11.683 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green plant/1" type="sphere" pos="3.294 11.683 1.000" size="0.300" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green plant/2" type="cylinder" pos="3.294 11.683 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black desk" type="box" pos="0.400 10.232 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="black desk/0" type="box" pos="0.400 10.232 0.725" size="0.300 0.600 0.025" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black desk/1" type="box" pos="0.400 9.652 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black desk/2" type="box" pos="0.400 10.812 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp" type="cylinder" pos="1.685 8.777 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="red lamp/0" type="cylinder" pos="1.685 8.777 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/1" type="cylinder" pos="1.685 8.777 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/2" type="cylinder" pos="1.685 8.777 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue cabinet" type="box" pos="4.749 11.733 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="blue cabinet/0" type="box" pos="4.749 11.733 0.500" size="0.500 0.250 0.500" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue cabinet/1" type="box" pos="4.749 11.473 0.500" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp" type="cylinder" pos="6.264 11.783 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="blue lamp/0" type="cylinder" pos="6.264 11.783 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/1" type="cylinder" pos="6.264 11.783 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/2" type="cylinder" pos="6.264 11.783 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf" type="box" pos="10.080 11.783 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="red bookshelf/0" type="box" pos="10.080 11.783 0.950" size="0.600 0.200 0.950" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/1" type="box" pos="10.080 11.573 0.380" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/2" type="box" pos="10.080 11.573 0.760" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/3" type="box" pos="10.080 11.573 1.140" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/4" type="box" pos="10.080 11.573 1.520" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
