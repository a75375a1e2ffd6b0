<mujoco model="house_011">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.474 5.880 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.474 5.880 0" size="7.474 7.880 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.474 5.880 2.520" size="5.574 5.980 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="1.702 1.696 0.001" size="1.702 1.696 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="5.003 1.696 0.001" size="1.598 1.696 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="8.775 1.696 0.001" size="2.173 1.696 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="1.702 5.640 0.001" size="1.702 2.247 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="5.003 5.640 0.001" size="1.598 2.247 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="8.775 5.640 0.001" size="2.173 2.247 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.702 9.823 0.001" size="1.702 1.936 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="5.003 9.823 0.001" size="1.598 1.936 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="8.775 9.823 0.001" size="2.173 1.936 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.474 0.000 1.250" size="5.524 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.474 11.759 1.250" size="5.524 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.880 1.250" size="0.050 5.930 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.948 5.880 1.250" size="0.050 5.930 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.405 0.528 1.250" size="0.050 0.578 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.405 2.724 1.250" size="0.050 0.718 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="6.602 1.696 1.250" size="0.050 1.746 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.405 4.205 1.250" size="0.050 0.862 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.405 6.952 1.250" size="0.050 0.985 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="6.602 4.786 1.250" size="0.050 1.444 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="6.602 7.534 1.250" size="0.050 0.403 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="3.405 9.823 1.250" size="0.050 1.986 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="6.602 8.957 1.250" size="0.050 1.120 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="6.602 11.393 1.250" size="0.050 0.416 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="1.702 3.392 1.250" size="1.752 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="3.935 3.392 1.250" size="0.580 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.034 3.392 1.250" size="0.618 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="7.868 3.392 1.250" size="1.317 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="10.542 3.392 1.250" size="0.456 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.918 7.887 1.250" size="0.968 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.120 7.887 1.250" size="0.335 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="4.166 7.887 1.250" size="0.811 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="6.264 7.887 1.250" size="0.387 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="8.775 7.887 1.250" size="2.223 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="red desk" type="box" pos="0.937 2.992 0.375" size="0.600 0.300 0.375" rgba="0.850 0.120 0.100 1" group="1"/>
    <geom name="white fridge" type="box" pos="0.450 1.341 0.900" size="0.350 0.400 0.900" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="pink desk" type="box" pos="6.202 1.476 0.375" size="0.300 0.600 0.375" rgba="0.980 0.550 0.700 1" group="1"/>
    <geom name="blue fridge" type="box" pos="7.264 0.450 0.900" size="0.400 0.350 0.900" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="blue bookshelf" type="box" pos="0.300 5.794 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="green desk" type="box" pos="2.293 3.792 0.375" size="0.600 0.300 0.375" rgba="0.120 0.620 0.200 1" group="1"/>
    <geom name="white plant" type="cylinder" pos="7.002 4.368 0.650" size="0.300 0.650" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="purple sofa" type="box" pos="9.082 7.362 0.400" size="0.950 0.425 0.400" rgba="0.500 0.150 0.650 1" group="1"/>
    <geom name="orange lamp" type="cylinder" pos="0.395 11.459 0.850" size="0.200 0.850" rgba="0.980 0.500 0.050 1" group="1"/>
    <geom name="green armchair" type="box" pos="4.323 11.209 0.450" size="0.450 0.450 0.450" rgba="0.120 0.620 0.200 1" group="1"/>
    <geom name="blue desk" type="box" pos="9.857 8.287 0.375" size="0.600 0.300 0.375" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="green bookshelf" type="box" pos="9.157 11.459 0.950" size="0.600 0.200 0.950" rgba="0.120 0.620 0.200 1" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
