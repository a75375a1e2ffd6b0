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
    <geom name="purple lamp" type="cylinder" pos="0.300 1.999 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="purple lamp/0" type="cylinder" pos="0.300 1.999 0.020" size="0.140 0.020" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp/1" type="cylinder" pos="0.300 1.999 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple lamp/2" type="cylinder" pos="0.300 1.999 1.550" size="0.200 0.150" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser" type="box" pos="1.365 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="blue dresser/0" type="box" pos="1.365 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/1" type="box" pos="1.365 0.610 0.300" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/2" type="box" pos="1.365 0.610 0.600" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/3" type="box" pos="1.365 0.610 0.900" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange barrel" type="cylinder" pos="6.788 0.450 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="orange barrel/0" type="cylinder" pos="6.788 0.450 0.450" size="0.350 0.450" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange barrel/1" type="cylinder" pos="6.788 0.450 0.150" size="0.360 0.025" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange barrel/2" type="cylinder" pos="6.788 0.450 0.750" size="0.360 0.025" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed" type="box" pos="10.067 1.983 0.300" size="0.750 1.000 0.300" rgba="0 0 0 0" group="3"/>
    <geom name="white bed/0" type="box" pos="10.017 1.983 0.220" size="0.700 1.000 0.220" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed/1" type="box" pos="10.777 1.983 0.500" size="0.040 1.000 0.500" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bed/2" type="box" pos="10.517 1.983 0.500" size="0.150 0.700 0.060" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white cabinet" type="box" pos="0.350 6.662 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="white cabinet/0" type="box" pos="0.350 6.662 0.500" size="0.250 0.500 0.500" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white cabinet/1" type="box" pos="0.610 6.662 0.500" size="0.012 0.475 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser" type="box" pos="2.961 8.166 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="yellow dresser/0" type="box" pos="2.961 8.166 0.600" size="0.500 0.250 0.600" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/1" type="box" pos="2.961 7.906 0.300" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/2" type="box" pos="2.961 7.906 0.600" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow dresser/3" type="box" pos="2.961 7.906 0.900" size="0.475 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table" type="box" pos="4.764 7.592 0.375" size="0.400 0.650 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="purple table/0" type="box" pos="4.764 7.592 0.725" size="0.400 0.650 0.025" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/1" type="box" pos="4.424 7.002 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/2" type="box" pos="5.104 7.002 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/3" type="box" pos="4.424 8.182 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple table/4" type="box" pos="5.104 8.182 0.350" size="0.030 0.030 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table" type="box" pos="9.976 8.016 0.375" size="0.650 0.400 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="black table/0" type="box" pos="9.976 8.016 0.725" size="0.650 0.400 0.025" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/1" type="box" pos="9.386 8.356 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/2" type="box" pos="9.386 7.676 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/3" type="box" pos="10.566 8.356 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/4" type="box" pos="10.566 7.676 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
