<mujoco model="box_room">
  <!-- A 4 m x 4 m walled room with a pillar and one red poster: the small scene
       the harness tests use (tests/harness/cli_test_util.cc, BoxRoomScene(true)).
       Trials here take about 1-3 s each. -->
  <statistic extent="5" center="2 2 1"/>
  <visual><map znear="0.01" zfar="10"/><headlight ambient="0.5 0.5 0.5" diffuse="0.5 0.5 0.5"/></visual>
  <worldbody>
    <light pos="2 2 2.4" dir="0 0 -1"/>
    <geom name="floor" type="box" size="2 2 0.01" pos="2 2 -0.01" rgba="0.6 0.6 0.6 1"/>
    <geom name="wall_south" type="box" size="2 0.05 1.25" pos="2 -0.05 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_north" type="box" size="2 0.05 1.25" pos="2 4.05 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_west" type="box" size="0.05 2 1.25" pos="-0.05 2 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="wall_east" type="box" size="0.05 2 1.25" pos="4.05 2 1.25" rgba="0.9 0.9 0.85 1"/>
    <geom name="pillar" type="box" size="0.2 0.2 1.25" pos="2 2 1.25" rgba="0.5 0.3 0.2 1"/>
    <body name="feature_poster" pos="3.98 1 1.2">
      <geom type="box" size="0.01 0.4 0.3" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
