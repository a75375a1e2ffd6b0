<mujoco model="house_005">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.300 5.376 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.300 5.376 0" size="7.300 7.376 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.300 5.376 2.520" size="5.400 5.476 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.597 1.600 0.001" size="1.597 1.600 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="5.008 1.600 0.001" size="1.815 1.600 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="8.712 1.600 0.001" size="1.889 1.600 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="1.597 4.782 0.001" size="1.597 1.583 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.008 4.782 0.001" size="1.815 1.583 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="8.712 4.782 0.001" size="1.889 1.583 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.597 8.558 0.001" size="1.597 2.194 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="5.008 8.558 0.001" size="1.815 2.194 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="8.712 8.558 0.001" size="1.889 2.194 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.300 0.000 1.250" size="5.350 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.300 10.751 1.250" size="5.350 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.376 1.250" size="0.050 5.426 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.601 5.376 1.250" size="0.050 5.426 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.193 0.449 1.250" size="0.050 0.499 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.193 2.549 1.250" size="0.050 0.700 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="6.822 0.568 1.250" size="0.050 0.618 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="6.822 2.668 1.250" size="0.050 0.581 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.193 3.768 1.250" size="0.050 0.619 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.193 5.851 1.250" size="0.050 0.564 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="6.822 3.551 1.250" size="0.050 0.402 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="6.822 5.634 1.250" size="0.050 0.780 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="3.193 7.272 1.250" size="0.050 0.958 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="3.193 9.966 1.250" size="0.050 0.835 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="6.822 6.680 1.250" size="0.050 0.366 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="6.822 9.374 1.250" size="0.050 1.427 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="1.597 3.199 1.250" size="1.647 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.233 3.199 1.250" size="1.090 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.548 3.199 1.250" size="0.325 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="8.712 3.199 1.250" size="1.939 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.722 6.364 1.250" size="0.772 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="2.819 6.364 1.250" size="0.424 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="5.008 6.364 1.250" size="1.865 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="7.728 6.364 1.250" size="0.955 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_1" type="box" pos="10.117 6.364 1.250" size="0.534 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="orange dresser" type="box" pos="0.819 2.849 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="orange dresser/0" type="box" pos="0.819 2.849 0.600" size="0.500 0.250 0.600" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange dresser/1" type="box" pos="0.819 2.589 0.300" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange dresser/2" type="box" pos="0.819 2.589 0.600" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange dresser/3" type="box" pos="0.819 2.589 0.900" size="0.475 0.012 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple desk" type="box" pos="10.201 2.312 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="purple desk/0" type="box" pos="10.201 2.312 0.725" size="0.300 0.600 0.025" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple desk/1" type="box" pos="10.201 2.892 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple desk/2" type="box" pos="10.201 1.732 0.350" size="0.270 0.020 0.350" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow plant" type="cylinder" pos="9.307 0.400 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="yellow plant/0" type="cylinder" pos="9.307 0.400 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow plant/1" type="sphere" pos="9.307 0.400 1.000" size="0.300" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow plant/2" type="cylinder" pos="9.307 0.400 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp" type="cylinder" pos="0.300 5.103 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="orange lamp/0" type="cylinder" pos="0.300 5.103 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/1" type="cylinder" pos="0.300 5.103 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/2" type="cylinder" pos="0.300 5.103 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp" type="cylinder" pos="0.691 3.499 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="pink lamp/0" type="cylinder" pos="0.691 3.499 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/1" type="cylinder" pos="0.691 3.499 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/2" type="cylinder" pos="0.691 3.499 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant" type="cylinder" pos="4.846 5.964 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="blue plant/0" type="cylinder" pos="4.846 5.964 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant/1" type="sphere" pos="4.846 5.964 1.000" size="0.300" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant/2" type="cylinder" pos="4.846 5.964 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow desk" type="box" pos="10.201 3.955 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="yellow desk/0" type="box" pos="10.201 3.955 0.725" size="0.300 0.600 0.025" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow desk/1" type="box" pos="10.201 4.535 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow desk/2" type="box" pos="10.201 3.375 0.350" size="0.270 0.020 0.350" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf" type="box" pos="0.300 8.377 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="blue bookshelf/0" type="box" pos="0.300 8.377 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/1" type="box" pos="0.510 8.377 0.380" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/2" type="box" pos="0.510 8.377 0.760" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/3" type="box" pos="0.510 8.377 1.140" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/4" type="box" pos="0.510 8.377 1.520" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp" type="cylinder" pos="4.153 6.664 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="yellow lamp/0" type="cylinder" pos="4.153 6.664 0.020" size="0.140 0.020" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/1" type="cylinder" pos="4.153 6.664 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow lamp/2" type="cylinder" pos="4.153 6.664 1.550" size="0.200 0.150" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green sofa" type="box" pos="8.009 10.226 0.400" size="0.950 0.425 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="green sofa/0" type="box" pos="8.009 10.176 0.210" size="0.950 0.375 0.210" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green sofa/1" type="box" pos="8.009 10.551 0.400" size="0.950 0.100 0.400" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green sofa/2" type="box" pos="7.139 10.176 0.300" size="0.080 0.375 0.300" rgba="0.096 0.496 0.160 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green sofa/3" type="box" pos="8.879 10.176 0.300" size="0.080 0.375 0.300" rgba="0.096 0.496 0.160 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf" type="box" pos="10.301 9.073 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="purple bookshelf/0" type="box" pos="10.301 9.073 0.950" size="0.200 0.600 0.950" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/1" type="box" pos="10.091 9.073 0.380" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/2" type="box" pos="10.091 9.073 0.760" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/3" type="box" pos="10.091 9.073 1.140" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/4" type="box" pos="10.091 9.073 1.520" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
