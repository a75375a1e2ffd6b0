<mujoco model="house_016">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="6.017 4.043 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="6.017 4.043 0" size="8.017 6.043 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="6.017 4.043 2.520" size="6.117 4.143 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="1.777 1.824 0.001" size="1.777 1.824 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="5.637 1.824 0.001" size="2.084 1.824 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="9.878 1.824 0.001" size="2.156 1.824 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="1.777 5.867 0.001" size="1.777 2.218 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.637 5.867 0.001" size="2.084 2.218 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="9.878 5.867 0.001" size="2.156 2.218 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="6.017 0.000 1.250" size="6.067 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="6.017 8.085 1.250" size="6.067 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 4.043 1.250" size="0.050 4.093 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="12.033 4.043 1.250" size="0.050 4.093 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.553 1.072 1.250" size="0.050 1.122 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.553 3.396 1.250" size="0.050 0.302 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.722 0.355 1.250" size="0.050 0.405 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="7.722 2.679 1.250" size="0.050 1.020 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.553 5.867 1.250" size="0.050 2.268 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.722 4.967 1.250" size="0.050 1.369 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="7.722 7.686 1.250" size="0.050 0.450 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.896 3.649 1.250" size="0.946 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.173 3.649 1.250" size="0.430 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.516 3.649 1.250" size="1.013 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="7.100 3.649 1.250" size="0.672 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.635 3.649 1.250" size="0.963 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.291 3.649 1.250" size="0.793 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="green cabinet" type="box" pos="3.203 0.657 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="green cabinet/0" type="box" pos="3.203 0.657 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green cabinet/1" type="box" pos="2.943 0.657 0.500" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table" type="box" pos="0.500 1.373 0.375" size="0.400 0.650 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="black table/0" type="box" pos="0.500 1.373 0.725" size="0.400 0.650 0.025" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/1" type="box" pos="0.160 0.783 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/2" type="box" pos="0.840 0.783 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/3" type="box" pos="0.160 1.963 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black table/4" type="box" pos="0.840 1.963 0.350" size="0.030 0.030 0.350" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair" type="box" pos="4.103 0.820 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="red armchair/0" type="box" pos="4.153 0.820 0.210" size="0.400 0.450 0.210" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/1" type="box" pos="3.753 0.820 0.450" size="0.100 0.450 0.450" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/2" type="box" pos="4.153 0.450 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red armchair/3" type="box" pos="4.153 1.190 0.300" size="0.400 0.080 0.300" rgba="0.680 0.096 0.080 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair" type="box" pos="11.483 1.549 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="blue armchair/0" type="box" pos="11.433 1.549 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/1" type="box" pos="11.833 1.549 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/2" type="box" pos="11.433 1.919 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/3" type="box" pos="11.433 1.179 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp" type="cylinder" pos="8.022 3.221 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="yellow lamp/0" type="cylinder" pos="8.022 3.221 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/1" type="cylinder" pos="8.022 3.221 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/2" type="cylinder" pos="8.022 3.221 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp" type="cylinder" pos="0.300 7.230 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="blue lamp/0" type="cylinder" pos="0.300 7.230 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/1" type="cylinder" pos="0.300 7.230 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/2" type="cylinder" pos="0.300 7.230 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk" type="box" pos="4.567 7.685 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink desk/0" type="box" pos="4.567 7.685 0.725" size="0.600 0.300 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/1" type="box" pos="3.987 7.685 0.350" size="0.020 0.270 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/2" type="box" pos="5.147 7.685 0.350" size="0.020 0.270 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser" type="box" pos="11.683 5.859 0.600" size="0.250 0.500 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="blue dresser/0" type="box" pos="11.683 5.859 0.600" size="0.250 0.500 0.600" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/1" type="box" pos="11.423 5.859 0.300" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/2" type="box" pos="11.423 5.859 0.600" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/3" type="box" pos="11.423 5.859 0.900" size="0.012 0.475 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
