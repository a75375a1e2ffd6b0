<mujoco model="house_012">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.261 3.293 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.261 3.293 0" size="7.261 5.293 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.261 3.293 2.520" size="5.361 3.393 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.531 1.644 0.001" size="1.531 1.644 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="5.258 1.644 0.001" size="2.196 1.644 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor dining room" type="box" pos="8.988 1.644 0.001" size="1.534 1.644 0.001" rgba="0.550 0.300 0.220 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="1.531 4.937 0.001" size="1.531 1.649 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="5.258 4.937 0.001" size="2.196 1.649 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="8.988 4.937 0.001" size="1.534 1.649 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.261 0.000 1.250" size="5.311 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.261 6.587 1.250" size="5.311 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 3.293 1.250" size="0.050 3.343 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="10.523 3.293 1.250" size="0.050 3.343 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.063 0.643 1.250" size="0.050 0.693 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.063 2.786 1.250" size="0.050 0.551 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="7.454 0.431 1.250" size="0.050 0.481 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="7.454 2.575 1.250" size="0.050 0.763 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.063 3.773 1.250" size="0.050 0.535 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.063 5.922 1.250" size="0.050 0.715 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="7.454 4.027 1.250" size="0.050 0.789 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_1" type="box" pos="7.454 6.177 1.250" size="0.050 0.460 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.555 3.288 1.250" size="0.605 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.587 3.288 1.250" size="0.526 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="5.258 3.288 1.250" size="2.246 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="7.906 3.288 1.250" size="0.502 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="9.941 3.288 1.250" size="0.632 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="red lamp" type="cylinder" pos="1.060 0.300 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="red lamp/0" type="cylinder" pos="1.060 0.300 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/1" type="cylinder" pos="1.060 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/2" type="cylinder" pos="1.060 0.300 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf" type="box" pos="5.407 0.300 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="red bookshelf/0" type="box" pos="5.407 0.300 0.950" size="0.600 0.200 0.950" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/1" type="box" pos="5.407 0.510 0.380" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/2" type="box" pos="5.407 0.510 0.760" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/3" type="box" pos="5.407 0.510 1.140" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red bookshelf/4" type="box" pos="5.407 0.510 1.520" size="0.570 0.012 0.015" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green fridge" type="box" pos="5.708 2.838 0.900" size="0.400 0.350 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="green fridge/0" type="box" pos="5.708 2.838 0.900" size="0.400 0.350 0.900" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green fridge/1" type="box" pos="5.708 2.478 0.900" size="0.380 0.012 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf" type="box" pos="10.223 1.307 0.950" size="0.200 0.600 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="green bookshelf/0" type="box" pos="10.223 1.307 0.950" size="0.200 0.600 0.950" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/1" type="box" pos="10.013 1.307 0.380" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/2" type="box" pos="10.013 1.307 0.760" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/3" type="box" pos="10.013 1.307 1.140" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green bookshelf/4" type="box" pos="10.013 1.307 1.520" size="0.012 0.570 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk" type="box" pos="0.786 6.187 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="blue desk/0" type="box" pos="0.786 6.187 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/1" type="box" pos="0.206 6.187 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/2" type="box" pos="1.366 6.187 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black fridge" type="box" pos="4.907 6.137 0.900" size="0.400 0.350 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="black fridge/0" type="box" pos="4.907 6.137 0.900" size="0.400 0.350 0.900" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black fridge/1" type="box" pos="4.907 5.777 0.900" size="0.380 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf" type="box" pos="5.375 3.588 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="black bookshelf/0" type="box" pos="5.375 3.588 0.950" size="0.600 0.200 0.950" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/1" type="box" pos="5.375 3.798 0.380" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/2" type="box" pos="5.375 3.798 0.760" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/3" type="box" pos="5.375 3.798 1.140" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black bookshelf/4" type="box" pos="5.375 3.798 1.520" size="0.570 0.012 0.015" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair" type="box" pos="9.973 5.919 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="blue armchair/0" type="box" pos="9.923 5.919 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/1" type="box" pos="10.323 5.919 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/2" type="box" pos="9.923 6.289 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/3" type="box" pos="9.923 5.549 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
