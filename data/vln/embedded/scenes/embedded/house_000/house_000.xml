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
    <geom name="white cabinet" type="box" pos="0.350 1.593 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="blue dresser" type="box" pos="1.977 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="purple lamp" type="cylinder" pos="7.688 2.350 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 1" group="1"/>
    <geom name="pink desk" type="box" pos="7.183 0.400 0.375" size="0.600 0.300 0.375" rgba="0.980 0.550 0.700 1" group="1"/>
    <geom name="black plant" type="cylinder" pos="8.388 0.560 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 1" group="1"/>
    <geom name="black desk" type="box" pos="8.388 2.831 0.375" size="0.300 0.600 0.375" rgba="0.060 0.060 0.060 1" group="1"/>
    <geom name="green barrel" type="cylinder" pos="3.997 6.974 0.450" size="0.350 0.450" rgba="0.120 0.620 0.200 1" group="1"/>
    <geom name="black bookshelf" type="box" pos="5.793 7.874 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 1" group="1"/>
    <geom name="blue bookshelf" type="box" pos="7.688 7.259 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="yellow sofa" type="box" pos="11.267 6.963 0.400" size="0.425 0.950 0.400" rgba="0.950 0.850 0.100 1" group="1"/>
    <geom name="pink barrel" type="cylinder" pos="8.624 7.724 0.450" size="0.350 0.450" rgba="0.980 0.550 0.700 1" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
