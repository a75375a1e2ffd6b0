<mujoco model="house_013">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="3.540 5.694 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="3.540 5.694 0" size="5.540 7.694 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="3.540 5.694 2.520" size="3.640 5.794 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.733 2.064 0.001" size="1.733 2.064 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="5.273 2.064 0.001" size="1.808 2.064 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="1.733 5.821 0.001" size="1.733 1.693 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="5.273 5.821 0.001" size="1.808 1.693 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="1.733 9.451 0.001" size="1.733 1.937 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="5.273 9.451 0.001" size="1.808 1.937 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="3.540 0.000 1.250" size="3.590 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="3.540 11.388 1.250" size="3.590 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.694 1.250" size="0.050 5.744 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="7.081 5.694 1.250" size="0.050 5.744 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.465 2.064 1.250" size="0.050 2.114 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.465 4.991 1.250" size="0.050 0.913 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.465 7.184 1.250" size="0.050 0.380 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="3.465 8.665 1.250" size="0.050 1.202 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="3.465 11.103 1.250" size="0.050 0.335 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.589 4.129 1.250" size="0.639 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.822 4.129 1.250" size="0.694 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="3.847 4.129 1.250" size="0.432 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.155 4.129 1.250" size="0.976 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.967 7.514 1.250" size="1.017 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.199 7.514 1.250" size="0.316 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="3.803 7.514 1.250" size="0.387 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="6.110 7.514 1.250" size="1.020 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="white desk" type="box" pos="2.212 0.400 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="white desk/0" type="box" pos="2.212 0.400 0.725" size="0.600 0.300 0.025" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white desk/1" type="box" pos="2.792 0.400 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white desk/2" type="box" pos="1.632 0.400 0.350" size="0.020 0.270 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant" type="cylinder" pos="6.681 2.247 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="purple plant/0" type="cylinder" pos="6.681 2.247 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant/1" type="sphere" pos="6.681 2.247 1.000" size="0.300" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant/2" type="cylinder" pos="6.681 2.247 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair" type="box" pos="6.090 0.550 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="blue armchair/0" type="box" pos="6.090 0.600 0.210" size="0.450 0.400 0.210" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/1" type="box" pos="6.090 0.200 0.450" size="0.450 0.100 0.450" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/2" type="box" pos="6.460 0.600 0.300" size="0.080 0.400 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/3" type="box" pos="5.720 0.600 0.300" size="0.080 0.400 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair" type="box" pos="0.550 5.939 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="white armchair/0" type="box" pos="0.600 5.939 0.210" size="0.400 0.450 0.210" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/1" type="box" pos="0.200 5.939 0.450" size="0.100 0.450 0.450" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/2" type="box" pos="0.600 5.569 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white armchair/3" type="box" pos="0.600 6.309 0.300" size="0.400 0.080 0.300" rgba="0.768 0.768 0.768 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue cabinet" type="box" pos="6.731 5.826 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="blue cabinet/0" type="box" pos="6.731 5.826 0.500" size="0.250 0.500 0.500" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue cabinet/1" type="box" pos="6.471 5.826 0.500" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black barrel" type="cylinder" pos="0.683 10.938 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="black barrel/0" type="cylinder" pos="0.683 10.938 0.450" size="0.350 0.450" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black barrel/1" type="cylinder" pos="0.683 10.938 0.150" size="0.360 0.025" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black barrel/2" type="cylinder" pos="0.683 10.938 0.750" size="0.360 0.025" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk" type="box" pos="0.400 8.443 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="blue desk/0" type="box" pos="0.400 8.443 0.725" size="0.300 0.600 0.025" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/1" type="box" pos="0.400 7.863 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/2" type="box" pos="0.400 9.023 0.350" size="0.270 0.020 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple cabinet" type="box" pos="5.492 11.038 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="purple cabinet/0" type="box" pos="5.492 11.038 0.500" size="0.500 0.250 0.500" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple cabinet/1" type="box" pos="5.492 10.778 0.500" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow fridge" type="box" pos="6.631 8.809 0.900" size="0.350 0.400 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="yellow fridge/0" type="box" pos="6.631 8.809 0.900" size="0.350 0.400 0.900" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow fridge/1" type="box" pos="6.271 8.809 0.900" size="0.012 0.380 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
