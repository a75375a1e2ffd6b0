<mujoco model="house_006">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="6.048 5.733 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="6.048 5.733 0" size="8.048 7.733 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="6.048 5.733 2.520" size="6.148 5.833 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="2.000 1.909 0.001" size="2.000 1.909 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="6.190 1.909 0.001" size="2.191 1.909 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="10.239 1.909 0.001" size="1.858 1.909 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="2.000 5.475 0.001" size="2.000 1.656 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="6.190 5.475 0.001" size="2.191 1.656 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="10.239 5.475 0.001" size="1.858 1.656 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="2.000 9.298 0.001" size="2.000 2.167 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="6.190 9.298 0.001" size="2.191 2.167 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="10.239 9.298 0.001" size="1.858 2.167 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="6.048 0.000 1.250" size="6.098 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="6.048 11.465 1.250" size="6.098 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.733 1.250" size="0.050 5.783 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="12.097 5.733 1.250" size="0.050 5.783 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="4.000 0.252 1.250" size="0.050 0.302 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="4.000 2.661 1.250" size="0.050 1.207 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="8.381 0.614 1.250" size="0.050 0.664 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="8.381 3.023 1.250" size="0.050 0.845 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="4.000 4.192 1.250" size="0.050 0.424 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="4.000 6.349 1.250" size="0.050 0.832 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="8.381 4.143 1.250" size="0.050 0.375 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="8.381 6.300 1.250" size="0.050 0.881 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="4.000 8.499 1.250" size="0.050 1.418 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="4.000 11.166 1.250" size="0.050 0.349 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v21_0" type="box" pos="8.381 9.298 1.250" size="0.050 2.217 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.313 3.818 1.250" size="0.363 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.813 3.818 1.250" size="1.237 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.404 3.818 1.250" size="0.454 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="7.095 3.818 1.250" size="1.336 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="9.092 3.818 1.250" size="0.761 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="11.450 3.818 1.250" size="0.697 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="0.991 7.131 1.250" size="1.041 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_1" type="box" pos="3.491 7.131 1.250" size="0.559 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="4.740 7.131 1.250" size="0.790 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="7.431 7.131 1.250" size="1.001 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_0" type="box" pos="9.391 7.131 1.250" size="1.060 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h12_1" type="box" pos="11.749 7.131 1.250" size="0.398 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="white bookshelf" type="box" pos="1.606 0.300 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="white bookshelf/0" type="box" pos="1.606 0.300 0.950" size="0.600 0.200 0.950" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/1" type="box" pos="1.606 0.510 0.380" size="0.570 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/2" type="box" pos="1.606 0.510 0.760" size="0.570 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/3" type="box" pos="1.606 0.510 1.140" size="0.570 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white bookshelf/4" type="box" pos="1.606 0.510 1.520" size="0.570 0.012 0.015" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red cabinet" type="box" pos="10.377 0.350 0.500" size="0.500 0.250 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="red cabinet/0" type="box" pos="10.377 0.350 0.500" size="0.500 0.250 0.500" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red cabinet/1" type="box" pos="10.377 0.610 0.500" size="0.475 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant" type="cylinder" pos="0.400 5.489 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="blue plant/0" type="cylinder" pos="0.400 5.489 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant/1" type="sphere" pos="0.400 5.489 1.000" size="0.300" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue plant/2" type="cylinder" pos="0.400 5.489 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel" type="cylinder" pos="0.450 9.051 0.450" size="0.350 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="white barrel/0" type="cylinder" pos="0.450 9.051 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel/1" type="cylinder" pos="0.450 9.051 0.150" size="0.360 0.025" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white barrel/2" type="cylinder" pos="0.450 9.051 0.750" size="0.360 0.025" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf" type="box" pos="8.081 8.085 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="blue bookshelf/0" type="box" pos="8.081 8.085 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/1" type="box" pos="7.871 8.085 0.380" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/2" type="box" pos="7.871 8.085 0.760" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/3" type="box" pos="7.871 8.085 1.140" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue bookshelf/4" type="box" pos="7.871 8.085 1.520" size="0.012 0.570 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange sofa" type="box" pos="6.627 10.940 0.400" size="0.950 0.425 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="orange sofa/0" type="box" pos="6.627 10.890 0.210" size="0.950 0.375 0.210" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange sofa/1" type="box" pos="6.627 11.265 0.400" size="0.950 0.100 0.400" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange sofa/2" type="box" pos="5.757 10.890 0.300" size="0.080 0.375 0.300" rgba="0.784 0.400 0.040 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange sofa/3" type="box" pos="7.497 10.890 0.300" size="0.080 0.375 0.300" rgba="0.784 0.400 0.040 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa" type="box" pos="10.048 10.940 0.400" size="0.950 0.425 0.400" rgba="0 0 0 0" group="3"/>
    <geom name="blue sofa/0" type="box" pos="10.048 10.890 0.210" size="0.950 0.375 0.210" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa/1" type="box" pos="10.048 11.265 0.400" size="0.950 0.100 0.400" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa/2" type="box" pos="9.178 10.890 0.300" size="0.080 0.375 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue sofa/3" type="box" pos="10.918 10.890 0.300" size="0.080 0.375 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black plant" type="cylinder" pos="9.269 7.531 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="black plant/0" type="cylinder" pos="9.269 7.531 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black plant/1" type="sphere" pos="9.269 7.531 1.000" size="0.300" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black plant/2" type="cylinder" pos="9.269 7.531 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
