<mujoco model="house_001">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="6.168 5.294 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="6.168 5.294 0" size="8.168 7.294 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="6.168 5.294 2.520" size="6.268 5.394 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="2.238 1.809 0.001" size="2.238 1.809 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="6.306 1.809 0.001" size="1.830 1.809 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="10.236 1.809 0.001" size="2.100 1.809 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="2.238 5.254 0.001" size="2.238 1.636 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="6.306 5.254 0.001" size="1.830 1.636 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="10.236 5.254 0.001" size="2.100 1.636 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="2.238 8.739 0.001" size="2.238 1.849 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="6.306 8.739 0.001" size="1.830 1.849 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="10.236 8.739 0.001" size="2.100 1.849 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="6.168 0.000 1.250" size="6.218 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="6.168 10.589 1.250" size="6.218 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.294 1.250" size="0.050 5.344 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="12.336 5.294 1.250" size="0.050 5.344 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.476 1.051 1.250" size="0.050 1.101 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="4.476 3.359 1.250" size="0.050 0.308 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="8.136 0.774 1.250" size="0.050 0.824 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="8.136 3.082 1.250" size="0.050 0.585 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.476 4.481 1.250" size="0.050 0.914 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="4.476 6.617 1.250" size="0.050 0.322 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="8.136 4.304 1.250" size="0.050 0.737 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="8.136 6.440 1.250" size="0.050 0.500 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="4.476 7.913 1.250" size="0.050 1.073 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="4.476 10.262 1.250" size="0.050 0.376 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="8.136 7.608 1.250" size="0.050 0.768 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_1" type="box" pos="8.136 9.957 1.250" size="0.050 0.681 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.896 3.617 1.250" size="0.946 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.634 3.617 1.250" size="0.892 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="6.306 3.617 1.250" size="1.880 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="9.370 3.617 1.250" size="1.283 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.969 3.617 1.250" size="0.417 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="2.238 6.890 1.250" size="2.288 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="5.502 6.890 1.250" size="1.076 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="7.832 6.890 1.250" size="0.354 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="8.708 6.890 1.250" size="0.622 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_1" type="box" pos="11.308 6.890 1.250" size="1.078 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="red desk" type="box" pos="0.400 1.721 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="red desk/0" type="box" pos="0.400 1.721 0.725" size="0.300 0.600 0.025" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red desk/1" type="box" pos="0.400 1.141 0.350" size="0.270 0.020 0.350" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red desk/2" type="box" pos="0.400 2.301 0.350" size="0.270 0.020 0.350" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black lamp" type="cylinder" pos="4.176 0.551 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="black lamp/0" type="cylinder" pos="4.176 0.551 0.020" size="0.140 0.020" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black lamp/1" type="cylinder" pos="4.176 0.551 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black lamp/2" type="cylinder" pos="4.176 0.551 1.550" size="0.200 0.150" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp" type="cylinder" pos="6.269 0.300 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="red lamp/0" type="cylinder" pos="6.269 0.300 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/1" type="cylinder" pos="6.269 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/2" type="cylinder" pos="6.269 0.300 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf" type="box" pos="9.487 0.300 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="black bookshelf/0" type="box" pos="9.487 0.300 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/1" type="box" pos="9.487 0.510 0.380" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/2" type="box" pos="9.487 0.510 0.760" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/3" type="box" pos="9.487 0.510 1.140" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/4" type="box" pos="9.487 0.510 1.520" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red fridge" type="box" pos="11.886 1.541 0.900" size="0.350 0.400 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="red fridge/0" type="box" pos="11.886 1.541 0.900" size="0.350 0.400 0.900" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red fridge/1" type="box" pos="11.526 1.541 0.900" size="0.012 0.380 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink cabinet" type="box" pos="0.350 5.460 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="pink cabinet/0" type="box" pos="0.350 5.460 0.500" size="0.250 0.500 0.500" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink cabinet/1" type="box" pos="0.610 5.460 0.500" size="0.012 0.475 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant" type="cylinder" pos="6.168 4.017 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="purple plant/0" type="cylinder" pos="6.168 4.017 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant/1" type="sphere" pos="6.168 4.017 1.000" size="0.300" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple plant/2" type="cylinder" pos="6.168 4.017 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp" type="cylinder" pos="4.776 4.312 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="orange lamp/0" type="cylinder" pos="4.776 4.312 0.020" size="0.140 0.020" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/1" type="cylinder" pos="4.776 4.312 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange lamp/2" type="cylinder" pos="4.776 4.312 1.550" size="0.200 0.150" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red cabinet" type="box" pos="11.986 6.001 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="red cabinet/0" type="box" pos="11.986 6.001 0.500" size="0.250 0.500 0.500" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red cabinet/1" type="box" pos="11.726 6.001 0.500" size="0.012 0.475 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp" type="cylinder" pos="0.300 8.489 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="pink lamp/0" type="cylinder" pos="0.300 8.489 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/1" type="cylinder" pos="0.300 8.489 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/2" type="cylinder" pos="0.300 8.489 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink table" type="box" pos="2.171 7.390 0.375" size="0.650 0.400 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink table/0" type="box" pos="2.171 7.390 0.725" size="0.650 0.400 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink table/1" type="box" pos="2.761 7.050 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink table/2" type="box" pos="2.761 7.730 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink table/3" type="box" pos="1.581 7.050 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink table/4" type="box" pos="1.581 7.730 0.350" size="0.030 0.030 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp" type="cylinder" pos="6.398 10.289 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="blue lamp/0" type="cylinder" pos="6.398 10.289 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/1" type="cylinder" pos="6.398 10.289 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/2" type="cylinder" pos="6.398 10.289 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk" type="box" pos="11.936 7.677 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink desk/0" type="box" pos="11.936 7.677 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/1" type="box" pos="11.936 8.257 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/2" type="box" pos="11.936 7.097 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf" type="box" pos="12.036 9.587 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="purple bookshelf/0" type="box" pos="12.036 9.587 0.950" size="0.200 0.600 0.950" rgba="0.500 0.150 0.650 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/1" type="box" pos="11.826 9.587 0.380" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/2" type="box" pos="11.826 9.587 0.760" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/3" type="box" pos="11.826 9.587 1.140" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="purple bookshelf/4" type="box" pos="11.826 9.587 1.520" size="0.012 0.570 0.015" rgba="0.275 0.083 0.358 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black fridge" type="box" pos="10.452 10.139 0.900" size="0.400 0.350 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="black fridge/0" type="box" pos="10.452 10.139 0.900" size="0.400 0.350 0.900" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black fridge/1" type="box" pos="10.452 9.779 0.900" size="0.380 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
