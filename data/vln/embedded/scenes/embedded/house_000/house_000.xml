<mujoco model="house_000">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.896 4.087 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.896 4.087 0" size="7.896 6.087 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.896 4.087 2.520" size="5.996 4.187 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="2.223 2.160 0.001" size="2.223 2.160 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="6.217 2.160 0.001" size="1.771 2.160 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="9.890 2.160 0.001" size="1.902 2.160 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="2.223 6.247 0.001" size="2.223 1.928 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="6.217 6.247 0.001" size="1.771 1.928 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="9.890 6.247 0.001" size="1.902 1.928 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.896 0.000 1.250" size="5.946 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.896 8.174 1.250" size="5.946 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 4.087 1.250" size="0.050 4.137 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="11.792 4.087 1.250" size="0.050 4.137 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.447 0.295 1.250" size="0.050 0.345 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="4.447 2.955 1.250" size="0.050 1.414 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.988 2.160 1.250" size="0.050 2.210 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.447 6.247 1.250" size="0.050 1.978 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.988 4.570 1.250" size="0.050 0.300 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="7.988 6.997 1.250" size="0.050 1.227 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.707 4.319 1.250" size="0.757 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.431 4.319 1.250" size="1.066 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.753 4.319 1.250" size="0.356 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="7.024 4.319 1.250" size="1.014 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.998 4.319 1.250" size="1.060 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.400 4.319 1.250" size="0.441 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="white cabinet" type="box" pos="0.350 1.593 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="white cabinet/0" type="box" pos="0.350 1.593 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white cabinet/1" type="box" pos="0.610 1.593 0.500" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser" type="box" pos="1.977 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="blue dresser/0" type="box" pos="1.977 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/1" type="box" pos="1.977 0.610 0.300" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/2" type="box" pos="1.977 0.610 0.600" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/3" type="box" pos="1.977 0.610 0.900" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp" type="cylinder" pos="7.688 2.350 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="purple lamp/0" type="cylinder" pos="7.688 2.350 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp/1" type="cylinder" pos="7.688 2.350 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp/2" type="cylinder" pos="7.688 2.350 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk" type="box" pos="7.183 0.400 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink desk/0" type="box" pos="7.183 0.400 0.725" size="0.600 0.300 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/1" type="box" pos="7.763 0.400 0.350" size="0.020 0.270 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/2" type="box" pos="6.603 0.400 0.350" size="0.020 0.270 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black plant" type="cylinder" pos="8.388 0.560 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="black plant/0" type="cylinder" pos="8.388 0.560 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black plant/1" type="sphere" pos="8.388 0.560 1.000" size="0.300" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black plant/2" type="cylinder" pos="8.388 0.560 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black desk" type="box" pos="8.388 2.831 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="black desk/0" type="box" pos="8.388 2.831 0.725" size="0.300 0.600 0.025" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black desk/1" type="box" pos="8.388 2.251 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black desk/2" type="box" pos="8.388 3.411 0.350" size="0.270 0.020 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green barrel" type="cylinder" pos="3.997 6.974 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="green barrel/0" type="cylinder" pos="3.997 6.974 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green barrel/1" type="cylinder" pos="3.997 6.974 0.150" size="0.360 0.025" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green barrel/2" type="cylinder" pos="3.997 6.974 0.750" size="0.360 0.025" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf" type="box" pos="5.793 7.874 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="black bookshelf/0" type="box" pos="5.793 7.874 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/1" type="box" pos="5.793 7.664 0.380" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/2" type="box" pos="5.793 7.664 0.760" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/3" type="box" pos="5.793 7.664 1.140" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/4" type="box" pos="5.793 7.664 1.520" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf" type="box" pos="7.688 7.259 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="blue bookshelf/0" type="box" pos="7.688 7.259 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/1" type="box" pos="7.478 7.259 0.380" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/2" type="box" pos="7.478 7.259 0.760" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/3" type="box" pos="7.478 7.259 1.140" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/4" type="box" pos="7.478 7.259 1.520" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow sofa" type="box" pos="11.267 6.963 0.400" size="0.425 0.950 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="yellow sofa/0" type="box" pos="11.217 6.963 0.210" size="0.375 0.950 0.210" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow sofa/1" type="box" pos="11.592 6.963 0.400" size="0.100 0.950 0.400" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow sofa/2" type="box" pos="11.217 7.833 0.300" size="0.375 0.080 0.300" rgba="0.760 0.680 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow sofa/3" type="box" pos="11.217 6.093 0.300" size="0.375 0.080 0.300" rgba="0.760 0.680 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink barrel" type="cylinder" pos="8.624 7.724 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="pink barrel/0" type="cylinder" pos="8.624 7.724 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink barrel/1" type="cylinder" pos="8.624 7.724 0.150" size="0.360 0.025" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink barrel/2" type="cylinder" pos="8.624 7.724 0.750" size="0.360 0.025" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
