<mujoco model="house_004">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="3.948 3.706 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="3.948 3.706 0" size="5.948 5.706 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="3.948 3.706 2.520" size="4.048 3.806 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.778 1.921 0.001" size="1.778 1.921 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.726 1.921 0.001" size="2.171 1.921 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.778 5.627 0.001" size="1.778 1.785 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="5.726 5.627 0.001" size="2.171 1.785 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="3.948 0.000 1.250" size="3.998 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="3.948 7.413 1.250" size="3.998 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 3.706 1.250" size="0.050 3.756 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="7.897 3.706 1.250" size="0.050 3.756 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.556 0.366 1.250" size="0.050 0.416 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.556 2.787 1.250" size="0.050 1.105 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.556 4.449 1.250" size="0.050 0.657 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.556 6.734 1.250" size="0.050 0.729 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.547 3.842 1.250" size="0.597 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.824 3.842 1.250" size="0.781 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="5.726 3.842 1.250" size="2.221 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="green cabinet" type="box" pos="0.350 1.572 0.500" size="0.250 0.500 0.500" rgba="0 0 0 0" group="3"/>
    <geom name="green cabinet/0" type="box" pos="0.350 1.572 0.500" size="0.250 0.500 0.500" rgba="0.120 0.620 0.200 1" contype="0" conaffinity="0" group="1"/>
    <geom name="green cabinet/1" type="box" pos="0.610 1.572 0.500" size="0.012 0.475 0.015" rgba="0.066 0.341 0.110 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp" type="cylinder" pos="1.698 0.300 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="red lamp/0" type="cylinder" pos="1.698 0.300 0.020" size="0.140 0.020" rgba="0.468 0.066 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/1" type="cylinder" pos="1.698 0.300 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="red lamp/2" type="cylinder" pos="1.698 0.300 1.550" size="0.200 0.150" rgba="0.850 0.120 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow plant" type="cylinder" pos="4.095 3.442 0.650" size="0.300 0.650" rgba="0 0 0 0" group="3"/>
    <geom name="yellow plant/0" type="cylinder" pos="4.095 3.442 0.180" size="0.180 0.180" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow plant/1" type="sphere" pos="4.095 3.442 1.000" size="0.300" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow plant/2" type="cylinder" pos="4.095 3.442 0.680" size="0.030 0.500" rgba="0.248 0.165 0.099 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white desk" type="box" pos="7.497 0.955 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="white desk/0" type="box" pos="7.497 0.955 0.725" size="0.300 0.600 0.025" rgba="0.960 0.960 0.960 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white desk/1" type="box" pos="7.497 1.535 0.350" size="0.270 0.020 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="white desk/2" type="box" pos="7.497 0.375 0.350" size="0.270 0.020 0.350" rgba="0.528 0.528 0.528 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair" type="box" pos="0.550 6.254 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="black armchair/0" type="box" pos="0.600 6.254 0.210" size="0.400 0.450 0.210" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair/1" type="box" pos="0.200 6.254 0.450" size="0.100 0.450 0.450" rgba="0.060 0.060 0.060 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair/2" type="box" pos="0.600 5.884 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="black armchair/3" type="box" pos="0.600 6.624 0.300" size="0.400 0.080 0.300" rgba="0.410 0.410 0.410 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp" type="cylinder" pos="2.753 7.113 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="blue lamp/0" type="cylinder" pos="2.753 7.113 0.020" size="0.140 0.020" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/1" type="cylinder" pos="2.753 7.113 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue lamp/2" type="cylinder" pos="2.753 7.113 1.550" size="0.200 0.150" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf" type="box" pos="6.758 4.142 0.950" size="0.600 0.200 0.950" rgba="0 0 0 0" group="3"/>
    <geom name="yellow bookshelf/0" type="box" pos="6.758 4.142 0.950" size="0.600 0.200 0.950" rgba="0.950 0.850 0.100 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/1" type="box" pos="6.758 4.352 0.380" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/2" type="box" pos="6.758 4.352 0.760" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/3" type="box" pos="6.758 4.352 1.140" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="yellow bookshelf/4" type="box" pos="6.758 4.352 1.520" size="0.570 0.012 0.015" rgba="0.522 0.468 0.055 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk" type="box" pos="7.497 6.213 0.375" size="0.300 0.600 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="pink desk/0" type="box" pos="7.497 6.213 0.725" size="0.300 0.600 0.025" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/1" type="box" pos="7.497 6.793 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink desk/2" type="box" pos="7.497 5.633 0.350" size="0.270 0.020 0.350" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
