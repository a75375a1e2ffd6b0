<mujoco model="house_014">
  <compiler angle="radian"/>
  <option timestep="0.005"/>
  <visual>
    <global offwidth="224" offheight="224"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="sun" pos="5.566 4.549 6" dir="0.2 0.3 -1" directional="true" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="ground" type="plane" pos="5.566 4.549 0" size="7.566 6.549 0.1" rgba="0.3 0.3 0.3 1" group="1"/>
    <geom name="ceiling" type="box" pos="5.566 4.549 2.520" size="5.666 4.649 0.02" rgba="0.95 0.95 0.93 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bathroom" type="box" pos="1.735 2.298 0.001" size="1.735 2.298 0.001" rgba="0.600 0.780 0.820 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor bedroom" type="box" pos="5.111 2.298 0.001" size="1.642 2.298 0.001" rgba="0.450 0.360 0.520 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor laundry room" type="box" pos="8.942 2.298 0.001" size="2.190 2.298 0.001" rgba="0.860 0.860 0.900 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor hallway" type="box" pos="1.735 6.848 0.001" size="1.735 2.251 0.001" rgba="0.720 0.660 0.500 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor kitchen" type="box" pos="5.111 6.848 0.001" size="1.642 2.251 0.001" rgba="0.800 0.800 0.740 1" contype="0" conaffinity="0" group="2"/>
    <geom name="floor playroom" type="box" pos="8.942 6.848 0.001" size="2.190 2.251 0.001" rgba="0.460 0.620 0.380 1" contype="0" conaffinity="0" group="2"/>
    <geom name="wall_s" type="box" pos="5.566 0.000 1.250" size="5.616 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_n" type="box" pos="5.566 9.099 1.250" size="5.616 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_w" type="box" pos="0.000 4.549 1.250" size="0.050 4.599 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_e" type="box" pos="11.132 4.549 1.250" size="0.050 4.599 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v00_0" type="box" pos="3.469 2.298 1.250" size="0.050 2.348 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_0" type="box" pos="6.753 0.447 1.250" size="0.050 0.497 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v01_1" type="box" pos="6.753 3.245 1.250" size="0.050 1.402 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_0" type="box" pos="3.469 5.579 1.250" size="0.050 1.033 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v10_1" type="box" pos="3.469 8.330 1.250" size="0.050 0.818 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_v11_0" type="box" pos="6.753 6.848 1.250" size="0.050 2.301 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_0" type="box" pos="0.735 4.597 1.250" size="0.785 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h00_1" type="box" pos="2.970 4.597 1.250" size="0.549 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_0" type="box" pos="4.235 4.597 1.250" size="0.815 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h01_1" type="box" pos="6.376 4.597 1.250" size="0.426 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_0" type="box" pos="7.446 4.597 1.250" size="0.743 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="wall_h02_1" type="box" pos="10.135 4.597 1.250" size="1.047 0.050 1.250" rgba="0.880 0.860 0.800 1" group="1"/>
    <geom name="purple dresser" type="box" pos="1.831 0.350 0.600" size="0.500 0.250 0.600" rgba="0.500 0.150 0.650 1" group="1"/>
    <geom name="red bookshelf" type="box" pos="3.769 0.787 0.950" size="0.200 0.600 0.950" rgba="0.850 0.120 0.100 1" group="1"/>
    <geom name="white table" type="box" pos="10.632 2.421 0.375" size="0.400 0.650 0.375" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="red armchair" type="box" pos="0.944 8.549 0.450" size="0.450 0.450 0.450" rgba="0.850 0.120 0.100 1" group="1"/>
    <geom name="white barrel" type="cylinder" pos="0.450 6.676 0.450" size="0.350 0.450" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="pink cabinet" type="box" pos="4.317 8.749 0.500" size="0.500 0.250 0.500" rgba="0.980 0.550 0.700 1" group="1"/>
    <geom name="black sofa" type="box" pos="6.228 7.433 0.400" size="0.425 0.950 0.400" rgba="0.060 0.060 0.060 1" group="1"/>
    <geom name="white dresser" type="box" pos="7.103 7.080 0.600" size="0.250 0.500 0.600" rgba="0.960 0.960 0.960 1" group="1"/>
    <geom name="blue sofa" type="box" pos="10.607 7.154 0.400" size="0.425 0.950 0.400" rgba="0.120 0.250 0.850 1" group="1"/>
    <camera name="ego" pos="0 0 1.25" fovy="90" mode="fixed"/>
    
  </worldbody>
</mujoco>
