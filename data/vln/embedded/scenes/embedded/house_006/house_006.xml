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
    <geom name="white bookshelf" type="box" pos="1.606 0.300 0.950" size="0.600 0.200 0.950" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="red cabinet" type="box" pos="10.377 0.350 0.500" size="0.500 0.250 0.500" rgba="0.850 0.120 0.100 1" group="1"/>
    <geom name="blue plant" type="cylinder" pos="0.400 5.489 0.650" size="0.300 0.650" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="white barrel" type="cylinder" pos="0.450 9.051 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="blue bookshelf" type="box" pos="8.081 8.085 0.950" size="0.200 0.600 0.950" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="orange sofa" type="box" pos="6.627 10.940 0.400" size="0.950 0.425 0.400" rgba="0.980 0.500 0.050 1" group="1"/>
    <geom name="blue sofa" type="box" pos="10.048 10.940 0.400" size="0.950 0.425 0.400" rgba="0.120 0.250 0.850 1" group="1"/>
    <geom name="black plant" type="cylinder" pos="9.269 7.531 0.650" size="0.300 0.650" rgba="0.060 0.060 0.060 1" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
