<mujoco model="house_003">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.458 4.258 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.458 4.258 0" size="7.458 6.258 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.458 4.258 2.520" size="5.558 4.358 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="2.132 2.179 0.001" size="2.132 2.179 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="6.036 2.179 0.001" size="1.771 2.179 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="9.362 2.179 0.001" size="1.555 2.179 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="2.132 6.437 0.001" size="2.132 2.079 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="6.036 6.437 0.001" size="1.771 2.079 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="9.362 6.437 0.001" size="1.555 2.079 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.458 0.000 1.250" size="5.508 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.458 8.516 1.250" size="5.508 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 4.258 1.250" size="0.050 4.308 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.917 4.258 1.250" size="0.050 4.308 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.264 0.647 1.250" size="0.050 0.697 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="4.264 3.326 1.250" size="0.050 1.082 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.807 0.812 1.250" size="0.050 0.862 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="7.807 3.491 1.250" size="0.050 0.917 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.264 6.437 1.250" size="0.050 2.129 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.807 5.218 1.250" size="0.050 0.910 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="7.807 7.797 1.250" size="0.050 0.769 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="1.120 4.358 1.250" size="1.170 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.752 4.358 1.250" size="0.562 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.675 4.358 1.250" size="0.461 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.947 4.358 1.250" size="0.910 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.139 4.358 1.250" size="0.382 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="10.194 4.358 1.250" size="0.773 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="purple lamp" type="cylinder" pos="0.300 1.999 0.850" size="0.200 0.850" rgba="0.500 0.150 0.650 1" group="1"/>
    <geom name="blue dresser" type="box" pos="1.365 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="orange barrel" type="cylinder" pos="6.788 0.450 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 1" group="1"/>
    <geom name="white bed" type="box" pos="10.067 1.983 0.300" size="0.750 1.000 0.300" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="white cabinet" type="box" pos="0.350 6.662 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="yellow dresser" type="box" pos="2.961 8.166 0.600" size="0.500 0.250 0.600" rgba="0.950 0.850 0.100 1" group="1"/>
    <geom name="purple table" type="box" pos="4.764 7.592 0.375" size="0.400 0.650 0.375" rgba="0.500 0.150 0.650 1" group="1"/>
    <geom name="black table" type="box" pos="9.976 8.016 0.375" size="0.650 0.400 0.375" rgba="0.060 0.060 0.060 1" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
