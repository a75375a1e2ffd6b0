<mujoco model="house_014">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.566 4.549 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.566 4.549 0" size="7.566 6.549 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.566 4.549 2.520" size="5.666 4.649 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.735 2.298 0.001" size="1.735 2.298 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.111 2.298 0.001" size="1.642 2.298 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="8.942 2.298 0.001" size="2.190 2.298 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.735 6.848 0.001" size="1.735 2.251 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="5.111 6.848 0.001" size="1.642 2.251 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="8.942 6.848 0.001" size="2.190 2.251 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.566 0.000 1.250" size="5.616 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.566 9.099 1.250" size="5.616 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 4.549 1.250" size="0.050 4.599 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="11.132 4.549 1.250" size="0.050 4.599 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.469 2.298 1.250" size="0.050 2.348 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="6.753 0.447 1.250" size="0.050 0.497 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="6.753 3.245 1.250" size="0.050 1.402 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.469 5.579 1.250" size="0.050 1.033 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.469 8.330 1.250" size="0.050 0.818 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="6.753 6.848 1.250" size="0.050 2.301 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.735 4.597 1.250" size="0.785 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.970 4.597 1.250" size="0.549 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.235 4.597 1.250" size="0.815 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.376 4.597 1.250" size="0.426 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="7.446 4.597 1.250" size="0.743 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="10.135 4.597 1.250" size="1.047 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="purple dresser" type="box" pos="1.831 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="purple dresser/0" type="box" pos="1.831 0.350 0.600" size="0.500 0.250 0.600" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser/1" type="box" pos="1.831 0.610 0.300" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser/2" type="box" pos="1.831 0.610 0.600" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple dresser/3" type="box" pos="1.831 0.610 0.900" size="0.475 0.012 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf" type="box" pos="3.769 0.787 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="red bookshelf/0" type="box" pos="3.769 0.787 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/1" type="box" pos="3.979 0.787 0.380" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/2" type="box" pos="3.979 0.787 0.760" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/3" type="box" pos="3.979 0.787 1.140" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/4" type="box" pos="3.979 0.787 1.520" size="0.012 0.570 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white table" type="box" pos="10.632 2.421 0.375" size="0.400 0.650 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="white table/0" type="box" pos="10.632 2.421 0.725" size="0.400 0.650 0.025" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white table/1" type="box" pos="10.972 3.011 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white table/2" type="box" pos="10.292 3.011 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white table/3" type="box" pos="10.972 1.831 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white table/4" type="box" pos="10.292 1.831 0.350" size="0.030 0.030 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair" type="box" pos="0.944 8.549 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="red armchair/0" type="box" pos="0.944 8.499 0.210" size="0.450 0.400 0.210" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/1" type="box" pos="0.944 8.899 0.450" size="0.450 0.100 0.450" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/2" type="box" pos="0.574 8.499 0.300" size="0.080 0.400 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/3" type="box" pos="1.314 8.499 0.300" size="0.080 0.400 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel" type="cylinder" pos="0.450 6.676 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="white barrel/0" type="cylinder" pos="0.450 6.676 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel/1" type="cylinder" pos="0.450 6.676 0.150" size="0.360 0.025" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel/2" type="cylinder" pos="0.450 6.676 0.750" size="0.360 0.025" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink cabinet" type="box" pos="4.317 8.749 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="pink cabinet/0" type="box" pos="4.317 8.749 0.500" size="0.500 0.250 0.500" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink cabinet/1" type="box" pos="4.317 8.489 0.500" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa" type="box" pos="6.228 7.433 0.400" size="0.425 0.950 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="black sofa/0" type="box" pos="6.178 7.433 0.210" size="0.375 0.950 0.210" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa/1" type="box" pos="6.553 7.433 0.400" size="0.100 0.950 0.400" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa/2" type="box" pos="6.178 8.303 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black sofa/3" type="box" pos="6.178 6.563 0.300" size="0.375 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser" type="box" pos="7.103 7.080 0.600" size="0.250 0.500 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="white dresser/0" type="box" pos="7.103 7.080 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/1" type="box" pos="7.363 7.080 0.300" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/2" type="box" pos="7.363 7.080 0.600" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/3" type="box" pos="7.363 7.080 0.900" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa" type="box" pos="10.607 7.154 0.400" size="0.425 0.950 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="blue sofa/0" type="box" pos="10.557 7.154 0.210" size="0.375 0.950 0.210" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa/1" type="box" pos="10.932 7.154 0.400" size="0.100 0.950 0.400" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa/2" type="box" pos="10.557 8.024 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa/3" type="box" pos="10.557 6.284 0.300" size="0.375 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
