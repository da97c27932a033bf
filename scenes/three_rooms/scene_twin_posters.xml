<!-- The three-room house (scene.xml, included unchanged) with a second copy of the travel poster
     in another room: feature_travel_twin on the kitchen's north wall (y = 6, x = 6.4, left of
     door BC), facing -y, the same image and size as feature_travel on the living room's south
     wall. Two objects no descriptor can tell apart, 6 m apart: the fault scenario
     faults/twin_posters.yaml checks that neither is associated with the other's landmark. -->
<mujoco model="three_rooms_twin_posters">
  <include file="scene.xml"/>
  <worldbody>
    <body name="feature_travel_twin" pos="6.4 5.942 1.2" xyaxes="1 0 0 0 0 1">  <!-- wall y=6, faces -y -->
      <geom name="feature_travel_twin_print" size="0.3 0.45 0.006" material="mat_travel"/>
    </body>
  </worldbody>
</mujoco>
