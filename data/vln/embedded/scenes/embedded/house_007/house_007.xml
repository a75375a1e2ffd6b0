<mujoco model="house_007">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="4.021 5.871 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="4.021 5.871 0" size="6.021 7.871 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="4.021 5.871 2.520" size="4.121 5.971 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="1.851 2.279 0.001" size="1.851 2.279 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="5.872 2.279 0.001" size="2.171 2.279 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="1.851 6.631 0.001" size="1.851 2.073 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor office" type="box" pos="5.872 6.631 0.001" size="2.171 2.073 0.001" rgba="0.400 0.420 0.460 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor living room" type="box" pos="1.851 10.223 0.001" size="1.851 1.518 0.001" rgba="0.620 0.480 0.330 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="5.872 10.223 0.001" size="2.171 1.518 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="4.021 0.000 1.250" size="4.071 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="4.021 11.741 1.250" size="4.071 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 5.871 1.250" size="0.050 5.921 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="8.042 5.871 1.250" size="0.050 5.921 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.701 0.405 1.250" size="0.050 0.455 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_1" type="box" pos="3.701 3.184 1.250" size="0.050 1.424 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.701 5.069 1.250" size="0.050 0.561 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.701 7.642 1.250" size="0.050 1.112 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_0" type="box" pos="3.701 9.129 1.250" size="0.050 0.474 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v20_1" type="box" pos="3.701 11.147 1.250" size="0.050 0.644 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="1.059 4.558 1.250" size="1.109 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="3.409 4.558 1.250" size="0.342 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="5.052 4.558 1.250" size="1.401 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="7.723 4.558 1.250" size="0.369 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h10_0" type="box" pos="1.851 8.704 1.250" size="1.901 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_0" type="box" pos="4.796 8.704 1.250" size="1.145 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h11_1" type="box" pos="7.466 8.704 1.250" size="0.626 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="blue dresser" type="box" pos="1.050 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="blue dresser/0" type="box" pos="1.050 0.350 0.600" size="0.500 0.250 0.600" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/1" type="box" pos="1.050 0.610 0.300" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/2" type="box" pos="1.050 0.610 0.600" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue dresser/3" type="box" pos="1.050 0.610 0.900" size="0.475 0.012 0.015" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser" type="box" pos="6.474 0.350 0.600" size="0.500 0.250 0.600" rgba="0 0 0 0" group="3"/>
    <geom name="pink dresser/0" type="box" pos="6.474 0.350 0.600" size="0.500 0.250 0.600" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser/1" type="box" pos="6.474 0.610 0.300" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser/2" type="box" pos="6.474 0.610 0.600" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink dresser/3" type="box" pos="6.474 0.610 0.900" size="0.475 0.012 0.015" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk" type="box" pos="1.467 8.304 0.375" size="0.600 0.300 0.375" rgba="0 0 0 0" group="3"/>
    <geom name="blue desk/0" type="box" pos="1.467 8.304 0.725" size="0.600 0.300 0.025" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/1" type="box" pos="0.887 8.304 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue desk/2" type="box" pos="2.047 8.304 0.350" size="0.020 0.270 0.350" rgba="0.066 0.138 0.468 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp" type="cylinder" pos="3.401 7.848 0.850" size="0.200 0.850" rgba="0 0 0 0" group="3"/>
    <geom name="pink lamp/0" type="cylinder" pos="3.401 7.848 0.020" size="0.140 0.020" rgba="0.539 0.303 0.385 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/1" type="cylinder" pos="3.401 7.848 0.850" size="0.025 0.850" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="pink lamp/2" type="cylinder" pos="3.401 7.848 1.550" size="0.200 0.150" rgba="0.980 0.550 0.700 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange fridge" type="box" pos="4.151 8.078 0.900" size="0.350 0.400 0.900" rgba="0 0 0 0" group="3"/>
    <geom name="orange fridge/0" type="box" pos="4.151 8.078 0.900" size="0.350 0.400 0.900" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange fridge/1" type="box" pos="4.511 8.078 0.900" size="0.012 0.380 0.015" rgba="0.539 0.275 0.028 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bed" type="box" pos="1.281 9.554 0.300" size="1.000 0.750 0.300" rgba="0 0 0 0" group="3"/>
    <geom name="orange bed/0" type="box" pos="1.281 9.604 0.220" size="1.000 0.700 0.220" rgba="0.980 0.500 0.050 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bed/1" type="box" pos="1.281 8.844 0.500" size="1.000 0.040 0.500" rgba="0.450 0.300 0.180 1" contype="0" conaffinity="0" group="1"/>
    <geom name="orange bed/2" type="box" pos="1.281 9.104 0.500" size="0.700 0.150 0.060" rgba="0.920 0.920 0.900 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair" type="box" pos="7.492 10.490 0.450" size="0.450 0.450 0.450" rgba="0 0 0 0" group="3"/>
    <geom name="blue armchair/0" type="box" pos="7.442 10.490 0.210" size="0.400 0.450 0.210" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/1" type="box" pos="7.842 10.490 0.450" size="0.100 0.450 0.450" rgba="0.120 0.250 0.850 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/2" type="box" pos="7.442 10.860 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <geom name="blue armchair/3" type="box" pos="7.442 10.120 0.300" size="0.400 0.080 0.300" rgba="0.096 0.200 0.680 1" contype="0" conaffinity="0" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
