<mujoco model="house_009">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.203 3.825 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.203 3.825 0" size="7.203 5.825 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.203 3.825 2.520" size="5.303 3.925 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="1.547 1.928 0.001" size="1.547 1.928 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="4.821 1.928 0.001" size="1.728 1.928 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="8.478 1.928 0.001" size="1.928 1.928 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="1.547 5.753 0.001" size="1.547 1.897 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="4.821 5.753 0.001" size="1.728 1.897 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="8.478 5.753 0.001" size="1.928 1.897 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.203 0.000 1.250" size="5.253 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.203 7.651 1.250" size="5.253 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 3.825 1.250" size="0.050 3.875 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.406 3.825 1.250" size="0.050 3.875 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.093 0.670 1.250" size="0.050 0.720 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.093 3.098 1.250" size="0.050 0.808 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="6.550 1.127 1.250" size="0.050 1.177 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="6.550 3.555 1.250" size="0.050 0.351 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.093 4.356 1.250" size="0.050 0.550 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.093 6.754 1.250" size="0.050 0.947 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="6.550 4.193 1.250" size="0.050 0.387 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="6.550 6.590 1.250" size="0.050 1.110 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.615 3.856 1.250" size="0.665 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.662 3.856 1.250" size="0.481 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="3.961 3.856 1.250" size="0.918 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.190 3.856 1.250" size="0.410 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="7.322 3.856 1.250" size="0.822 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="9.750 3.856 1.250" size="0.706 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="purple desk" type="box" pos="0.400 1.259 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="purple desk/0" type="box" pos="0.400 1.259 0.725" size="0.300 0.600 0.025" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple desk/1" type="box" pos="0.400 0.679 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple desk/2" type="box" pos="0.400 1.839 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp" type="cylinder" pos="6.250 0.400 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="yellow lamp/0" type="cylinder" pos="6.250 0.400 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/1" type="cylinder" pos="6.250 0.400 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/2" type="cylinder" pos="6.250 0.400 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp" type="cylinder" pos="9.825 0.300 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="pink lamp/0" type="cylinder" pos="9.825 0.300 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/1" type="cylinder" pos="9.825 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/2" type="cylinder" pos="9.825 0.300 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table" type="box" pos="8.079 0.500 0.375" size="0.650 0.400 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="purple table/0" type="box" pos="8.079 0.500 0.725" size="0.650 0.400 0.025" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/1" type="box" pos="8.669 0.160 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/2" type="box" pos="8.669 0.840 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/3" type="box" pos="7.489 0.160 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/4" type="box" pos="7.489 0.840 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp" type="cylinder" pos="0.300 5.412 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="orange lamp/0" type="cylinder" pos="0.300 5.412 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/1" type="cylinder" pos="0.300 5.412 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/2" type="cylinder" pos="0.300 5.412 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink cabinet" type="box" pos="1.636 7.301 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="pink cabinet/0" type="box" pos="1.636 7.301 0.500" size="0.500 0.250 0.500" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink cabinet/1" type="box" pos="1.636 7.041 0.500" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf" type="box" pos="4.699 7.351 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="black bookshelf/0" type="box" pos="4.699 7.351 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/1" type="box" pos="4.699 7.141 0.380" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/2" type="box" pos="4.699 7.141 0.760" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/3" type="box" pos="4.699 7.141 1.140" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/4" type="box" pos="4.699 7.141 1.520" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bookshelf" type="box" pos="7.403 7.351 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="orange bookshelf/0" type="box" pos="7.403 7.351 0.950" size="0.600 0.200 0.950" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bookshelf/1" type="box" pos="7.403 7.141 0.380" size="0.570 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bookshelf/2" type="box" pos="7.403 7.141 0.760" size="0.570 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bookshelf/3" type="box" pos="7.403 7.141 1.140" size="0.570 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bookshelf/4" type="box" pos="7.403 7.141 1.520" size="0.570 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser" type="box" pos="9.399 7.301 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="white dresser/0" type="box" pos="9.399 7.301 0.600" size="0.500 0.250 0.600" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/1" type="box" pos="9.399 7.041 0.300" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/2" type="box" pos="9.399 7.041 0.600" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white dresser/3" type="box" pos="9.399 7.041 0.900" size="0.475 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
