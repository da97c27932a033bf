<!-- The three-room house of the paper's experiment (PAPER_NOTES.md §6), environment only.
     World frame: floor in x-y, z up; the house fills x, y in [0, 10] m.

       y=10 +---------------------------------------+
            |  room C (study), x 0-10, y 6.05-10    |
            |                                       |
       y=6  +----[door AC]---------+---[door BC]----+
            |  room A (living)     |  room B        |
            |  x 0-4.95            |  (kitchen)     |
            |  y 0-5.95        [door AB]  x 5.05-10 |
            |                      |                |
       y=0  +----------------------+----------------+
           x=0                    x=5             x=10
     Doorways (1.4 m wide, 2.1 m high): AB in wall x=5 at y 2.3-3.7 (centre (5, 3));
     AC in wall y=6 at x 1.8-3.2 (centre (2.5, 6)); BC in wall y=6 at x 6.8-8.2 (centre (7.5, 6)).
     Walls 2.5 m high, 0.1 m thick; the outer walls lie outside [0, 10].

     Contract (DESIGN.md, "Scene files"): every visual feature is a body named feature_<name> with its
     frame at the object's visual centre; everything is a box or other solid, never a plane; names
     starting with "robot" are left to the simulator. Posters are thin boxes whose local +z is the
     outward normal and local +y is up (so the image shows once, upright and unmirrored).

     Features (world x, y, z of the frame; the wall each faces):
       room A: feature_travel (1.4, 0.008, 1.2) +y, feature_abstract (3.6, 0.008, 1.2) +y,
               feature_chart (4.942, 1.2, 1.2) -x
       room B: feature_movie (5.058, 1.2, 1.2) +x, feature_map (7.4, 0.008, 1.2) +y,
               feature_calendar (9.1, 5.942, 1.2) -y, feature_fridge (9.272, 3.0, 0.9) -x (door face)
       room C: feature_landscape (7.5, 9.992, 1.2) -y, feature_concert (9.992, 8.8, 1.2) -x,
               feature_chess (0.008, 9.2, 1.2) +x, feature_botanical (1.0, 6.058, 1.2) +y,
               feature_books (0.56, 7.684, 0.91) +x (spine face)
     Geom types used: box, cylinder, ellipsoid, sphere. Every piece of furniture crosses the laser
     plane (z = 0.3 m) except the 9 mm rug; no geom face lies exactly at z = 0.3 m. -->
<mujoco model="three_rooms">
  <compiler angle="radian"/>

  <!-- Pinned so that depth linearisation does not change with the scene:
       near = znear * extent = 0.05 m, far = zfar * extent = 30 m. -->
  <statistic extent="10" center="5 5 1.25"/>
  <visual>
    <global offwidth="640" offheight="480" fovy="60"/>
    <map znear="0.005" zfar="3"/>
    <quality shadowsize="0" offsamples="0"/>  <!-- no MSAA: ~3x faster on llvmpipe, edges barely differ -->
    <headlight ambient="0.40 0.40 0.40" diffuse="0.34 0.34 0.34" specular="0 0 0"/>
  </visual>

  <default>
    <geom type="box"/>
    <material specular="0.05" shininess="0.1" reflectance="0"/>
    <light castshadow="false" specular="0 0 0"/>
  </default>

  <asset>
    <!-- Posters (assets/recipe/make_textures.cc makes them; assets/SOURCES.md). -->
    <texture name="tex_travel" type="2d" file="../../assets/posters/travel.png"/>
    <texture name="tex_abstract" type="2d" file="../../assets/posters/abstract.png"/>
    <texture name="tex_chart" type="2d" file="../../assets/posters/chart.png"/>
    <texture name="tex_movie" type="2d" file="../../assets/posters/movie.png"/>
    <texture name="tex_map" type="2d" file="../../assets/posters/map.png"/>
    <texture name="tex_calendar" type="2d" file="../../assets/posters/calendar.png"/>
    <texture name="tex_landscape" type="2d" file="../../assets/posters/landscape.png"/>
    <texture name="tex_concert" type="2d" file="../../assets/posters/concert.png"/>
    <texture name="tex_chess" type="2d" file="../../assets/posters/chess.png"/>
    <texture name="tex_botanical" type="2d" file="../../assets/posters/botanical.png"/>
    <texture name="tex_fridge_front" type="2d" file="../../assets/objects/fridge_front.png"/>
    <texture name="tex_floor_wood" type="2d" file="../../assets/materials/floor_wood.png"/>

    <material name="mat_travel" texture="tex_travel" texrepeat="1 1" texuniform="false"/>
    <material name="mat_abstract" texture="tex_abstract" texrepeat="1 1" texuniform="false"/>
    <material name="mat_chart" texture="tex_chart" texrepeat="1 1" texuniform="false"/>
    <material name="mat_movie" texture="tex_movie" texrepeat="1 1" texuniform="false"/>
    <material name="mat_map" texture="tex_map" texrepeat="1 1" texuniform="false"/>
    <material name="mat_calendar" texture="tex_calendar" texrepeat="1 1" texuniform="false"/>
    <material name="mat_landscape" texture="tex_landscape" texrepeat="1 1" texuniform="false"/>
    <material name="mat_concert" texture="tex_concert" texrepeat="1 1" texuniform="false"/>
    <material name="mat_chess" texture="tex_chess" texrepeat="1 1" texuniform="false"/>
    <material name="mat_botanical" texture="tex_botanical" texrepeat="1 1" texuniform="false"/>
    <material name="mat_fridge_front" texture="tex_fridge_front" texrepeat="1 1" texuniform="false"/>
    <!-- 512 px of boards per 2 m of floor. -->
    <material name="mat_floor" texture="tex_floor_wood" texrepeat="0.5 0.5" texuniform="true"/>

    <!-- Plain materials: walls must stay low in visual entropy. -->
    <material name="mat_wall_a" rgba="0.86 0.82 0.74 1"/>
    <material name="mat_wall_b" rgba="0.80 0.85 0.78 1"/>
    <material name="mat_wall_c" rgba="0.78 0.82 0.88 1"/>
    <material name="mat_wall_outer" rgba="0.75 0.75 0.73 1"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1"/>
    <material name="mat_trim" rgba="0.93 0.92 0.88 1"/>
    <material name="mat_wood" rgba="0.55 0.38 0.24 1"/>
    <material name="mat_wood_dark" rgba="0.36 0.24 0.15 1"/>
    <material name="mat_wood_light" rgba="0.78 0.66 0.50 1"/>
    <material name="mat_fabric_sofa" rgba="0.36 0.42 0.50 1"/>
    <material name="mat_fabric_chair" rgba="0.62 0.45 0.30 1"/>
    <material name="mat_rug" rgba="0.62 0.30 0.26 1"/>
    <material name="mat_rug_border" rgba="0.80 0.70 0.52 1"/>
    <material name="mat_white_appliance" rgba="0.90 0.91 0.92 1"/>
    <material name="mat_steel" rgba="0.62 0.64 0.66 1" specular="0.4" shininess="0.5"/>
    <material name="mat_counter" rgba="0.30 0.30 0.32 1"/>
    <material name="mat_cabinet_b" rgba="0.92 0.90 0.84 1"/>
    <material name="mat_pot" rgba="0.70 0.38 0.25 1"/>
    <material name="mat_leaf" rgba="0.20 0.45 0.18 1"/>
    <material name="mat_leaf_light" rgba="0.32 0.56 0.22 1"/>
    <material name="mat_black" rgba="0.07 0.07 0.08 1"/>
    <material name="mat_lampshade" rgba="0.95 0.90 0.78 1"/>
    <material name="mat_book" rgba="1 1 1 1"/>
    <material name="mat_bed" rgba="0.85 0.86 0.90 1"/>
    <material name="mat_blanket" rgba="0.40 0.55 0.62 1"/>
  </asset>

  <worldbody>
    <!-- Lights: the headlight (above) follows the camera; two soft directional "sky" lights from
         above and a weak one from below for the ceiling. No shadows. -->
    <light name="light_sky_1" directional="true" pos="2.5 3 2.4" dir="0.6 0.35 -1" diffuse="0.30 0.30 0.28"/>
    <light name="light_sky_2" directional="true" pos="7.5 7 2.4" dir="-0.45 -0.6 -1" diffuse="0.26 0.26 0.28"/>
    <light name="light_bounce" directional="true" pos="5 5 0.1" dir="0.1 0.2 1" diffuse="0.34 0.33 0.30"/>

    <!-- Floor and ceiling: boxes, not planes. -->
    <geom name="floor" pos="5 5 -0.05" size="5.2 5.2 0.05" material="mat_floor"/>
    <geom name="ceiling" pos="5 5 2.55" size="5.2 5.2 0.05" material="mat_ceiling"/>

    <!-- Outer walls, outside [0, 10]; split per room for the colours. -->
    <geom name="wall_a_south" pos="2.45 -0.05 1.25" size="2.55 0.05 1.25" material="mat_wall_a"/>
    <geom name="wall_b_south" pos="7.55 -0.05 1.25" size="2.55 0.05 1.25" material="mat_wall_b"/>
    <geom name="wall_a_west" pos="-0.05 3.0 1.25" size="0.05 3.0 1.25" material="mat_wall_a"/>
    <geom name="wall_c_west" pos="-0.05 8.0 1.25" size="0.05 2.0 1.25" material="mat_wall_c"/>
    <geom name="wall_c_north" pos="5 10.05 1.25" size="5.1 0.05 1.25" material="mat_wall_c"/>
    <geom name="wall_b_east" pos="10.05 3.0 1.25" size="0.05 3.0 1.25" material="mat_wall_b"/>
    <geom name="wall_c_east" pos="10.05 8.0 1.25" size="0.05 2.0 1.25" material="mat_wall_c"/>

    <!-- Inner wall x = 5 (rooms A | B), y 0-5.95, doorway AB at y 2.3-3.7; one 5 cm leaf per room. -->
    <geom name="wall_ab_a_south" pos="4.975 1.15 1.25" size="0.025 1.15 1.25" material="mat_wall_a"/>
    <geom name="wall_ab_a_north" pos="4.975 4.825 1.25" size="0.025 1.125 1.25" material="mat_wall_a"/>
    <geom name="wall_ab_a_lintel" pos="4.975 3.0 2.3" size="0.025 0.7 0.2" material="mat_wall_a"/>
    <geom name="wall_ab_b_south" pos="5.025 1.15 1.25" size="0.025 1.15 1.25" material="mat_wall_b"/>
    <geom name="wall_ab_b_north" pos="5.025 4.825 1.25" size="0.025 1.125 1.25" material="mat_wall_b"/>
    <geom name="wall_ab_b_lintel" pos="5.025 3.0 2.3" size="0.025 0.7 0.2" material="mat_wall_b"/>

    <!-- Inner wall y = 6 (rooms A, B | C), doorways AC at x 1.8-3.2 and BC at x 6.8-8.2. -->
    <geom name="wall_c_a_west" pos="0.9 5.975 1.25" size="0.9 0.025 1.25" material="mat_wall_a"/>
    <geom name="wall_c_a_east" pos="4.1 5.975 1.25" size="0.9 0.025 1.25" material="mat_wall_a"/>
    <geom name="wall_c_a_lintel" pos="2.5 5.975 2.3" size="0.7 0.025 0.2" material="mat_wall_a"/>
    <geom name="wall_c_b_west" pos="5.9 5.975 1.25" size="0.9 0.025 1.25" material="mat_wall_b"/>
    <geom name="wall_c_b_east" pos="9.1 5.975 1.25" size="0.9 0.025 1.25" material="mat_wall_b"/>
    <geom name="wall_c_b_lintel" pos="7.5 5.975 2.3" size="0.7 0.025 0.2" material="mat_wall_b"/>
    <geom name="wall_c_c_west" pos="0.9 6.025 1.25" size="0.9 0.025 1.25" material="mat_wall_c"/>
    <geom name="wall_c_c_mid" pos="5.0 6.025 1.25" size="1.8 0.025 1.25" material="mat_wall_c"/>
    <geom name="wall_c_c_east" pos="9.1 6.025 1.25" size="0.9 0.025 1.25" material="mat_wall_c"/>
    <geom name="wall_c_c_lintel_ac" pos="2.5 6.025 2.3" size="0.7 0.025 0.2" material="mat_wall_c"/>
    <geom name="wall_c_c_lintel_bc" pos="7.5 6.025 2.3" size="0.7 0.025 0.2" material="mat_wall_c"/>

    <!-- Door frames (casings on both faces; they do not narrow the 1.4 m openings). -->
    <body name="door_frame_ab">
      <geom name="door_frame_ab_a_jamb_s" pos="4.94 2.26 1.09" size="0.01 0.04 1.09" material="mat_trim"/>
      <geom name="door_frame_ab_a_jamb_n" pos="4.94 3.74 1.09" size="0.01 0.04 1.09" material="mat_trim"/>
      <geom name="door_frame_ab_a_head" pos="4.94 3.0 2.14" size="0.01 0.78 0.04" material="mat_trim"/>
      <geom name="door_frame_ab_b_jamb_s" pos="5.06 2.26 1.09" size="0.01 0.04 1.09" material="mat_trim"/>
      <geom name="door_frame_ab_b_jamb_n" pos="5.06 3.74 1.09" size="0.01 0.04 1.09" material="mat_trim"/>
      <geom name="door_frame_ab_b_head" pos="5.06 3.0 2.14" size="0.01 0.78 0.04" material="mat_trim"/>
    </body>
    <body name="door_frame_ac">
      <geom name="door_frame_ac_a_jamb_w" pos="1.76 5.94 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_ac_a_jamb_e" pos="3.24 5.94 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_ac_a_head" pos="2.5 5.94 2.14" size="0.78 0.01 0.04" material="mat_trim"/>
      <geom name="door_frame_ac_c_jamb_w" pos="1.76 6.06 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_ac_c_jamb_e" pos="3.24 6.06 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_ac_c_head" pos="2.5 6.06 2.14" size="0.78 0.01 0.04" material="mat_trim"/>
    </body>
    <body name="door_frame_bc">
      <geom name="door_frame_bc_b_jamb_w" pos="6.76 5.94 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_bc_b_jamb_e" pos="8.24 5.94 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_bc_b_head" pos="7.5 5.94 2.14" size="0.78 0.01 0.04" material="mat_trim"/>
      <geom name="door_frame_bc_c_jamb_w" pos="6.76 6.06 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_bc_c_jamb_e" pos="8.24 6.06 1.09" size="0.04 0.01 1.09" material="mat_trim"/>
      <geom name="door_frame_bc_c_head" pos="7.5 6.06 2.14" size="0.78 0.01 0.04" material="mat_trim"/>
    </body>

    <!-- ===================== Room A: living room, x 0-4.95, y 0-5.95 ===================== -->
    <!-- Posters: 1.2 cm boards, front face 1.4 cm off the wall, centre 1.2 m high. -->
    <body name="feature_travel" pos="1.4 0.008 1.2" xyaxes="-1 0 0 0 0 1">  <!-- south wall, faces +y -->
      <geom name="feature_travel_print" size="0.3 0.45 0.006" material="mat_travel"/>
    </body>
    <body name="feature_abstract" pos="3.6 0.008 1.2" xyaxes="-1 0 0 0 0 1">  <!-- south wall, faces +y -->
      <geom name="feature_abstract_print" size="0.4 0.4 0.006" material="mat_abstract"/>
    </body>
    <body name="feature_chart" pos="4.942 1.2 1.2" xyaxes="0 -1 0 0 0 1">  <!-- wall x=5, faces -x -->
      <geom name="feature_chart_print" size="0.45 0.3 0.006" material="mat_chart"/>
    </body>

    <body name="sofa" pos="0.5 3.4 0">
      <geom name="sofa_seat" pos="0 0 0.21" size="0.45 1.0 0.21" material="mat_fabric_sofa"/>
      <geom name="sofa_back" pos="-0.325 0 0.635" size="0.125 1.0 0.215" material="mat_fabric_sofa"/>
      <geom name="sofa_arm_s" pos="0 -0.91 0.52" size="0.45 0.09 0.10" material="mat_fabric_sofa"/>
      <geom name="sofa_arm_n" pos="0 0.91 0.52" size="0.45 0.09 0.10" material="mat_fabric_sofa"/>
      <geom name="sofa_cushion_s" pos="0.06 -0.41 0.46" size="0.32 0.40 0.05" rgba="0.42 0.48 0.56 1"/>
      <geom name="sofa_cushion_n" pos="0.06 0.41 0.46" size="0.32 0.40 0.05" rgba="0.42 0.48 0.56 1"/>
    </body>
    <body name="rug" pos="1.5 3.4 0">
      <geom name="rug_border" pos="0 0 0.004" size="0.5 0.95 0.004" material="mat_rug_border"/>
      <geom name="rug_field" pos="0 0 0.0045" size="0.42 0.87 0.0045" material="mat_rug"/>
    </body>
    <body name="coffee_table" pos="1.5 3.4 0">
      <geom name="coffee_table_top" pos="0 0 0.40" size="0.28 0.45 0.02" material="mat_wood_light"/>
      <geom name="coffee_table_leg_1" pos="0.24 0.41 0.19" size="0.02 0.02 0.19" material="mat_wood_dark"/>
      <geom name="coffee_table_leg_2" pos="-0.24 0.41 0.19" size="0.02 0.02 0.19" material="mat_wood_dark"/>
      <geom name="coffee_table_leg_3" pos="0.24 -0.41 0.19" size="0.02 0.02 0.19" material="mat_wood_dark"/>
      <geom name="coffee_table_leg_4" pos="-0.24 -0.41 0.19" size="0.02 0.02 0.19" material="mat_wood_dark"/>
    </body>
    <body name="floor_lamp" pos="0.35 0.35 0">
      <geom name="floor_lamp_base" type="cylinder" pos="0 0 0.01" size="0.15 0.01" material="mat_black"/>
      <geom name="floor_lamp_pole" type="cylinder" pos="0 0 0.77" size="0.015 0.75" material="mat_steel"/>
      <geom name="floor_lamp_shade" type="cylinder" pos="0 0 1.55" size="0.2 0.15" material="mat_lampshade"/>
    </body>
    <body name="sideboard" pos="3.85 5.70 0">
      <geom name="sideboard_box" pos="0 0 0.40" size="0.5 0.22 0.40" material="mat_wood"/>
      <geom name="sideboard_vase" type="cylinder" pos="-0.25 0 0.92" size="0.07 0.12" material="mat_pot"/>
    </body>
    <body name="plant_a" pos="4.62 5.58 0">
      <geom name="plant_a_pot" type="cylinder" pos="0 0 0.2" size="0.17 0.2" material="mat_pot"/>
      <geom name="plant_a_leaves_1" type="ellipsoid" pos="0 0 0.72" size="0.25 0.25 0.32" material="mat_leaf"/>
      <geom name="plant_a_leaves_2" type="ellipsoid" pos="0.06 -0.05 0.98" size="0.16 0.16 0.22" material="mat_leaf_light"/>
      <geom name="plant_a_leaves_3" type="ellipsoid" pos="-0.08 0.05 0.85" size="0.18 0.14 0.2" material="mat_leaf_light"/>
    </body>

    <!-- ===================== Room B: kitchen, x 5.05-10, y 0-5.95 ===================== -->
    <body name="feature_movie" pos="5.058 1.2 1.2" xyaxes="0 1 0 0 0 1">  <!-- wall x=5, faces +x -->
      <geom name="feature_movie_print" size="0.3 0.45 0.006" material="mat_movie"/>
    </body>
    <body name="feature_map" pos="7.4 0.008 1.2" xyaxes="-1 0 0 0 0 1">  <!-- south wall, faces +y -->
      <geom name="feature_map_print" size="0.5 0.35 0.006" material="mat_map"/>
    </body>
    <body name="feature_calendar" pos="9.1 5.942 1.2" xyaxes="1 0 0 0 0 1">  <!-- wall y=6, faces -y -->
      <geom name="feature_calendar_print" size="0.35 0.45 0.006" material="mat_calendar"/>
    </body>
    <!-- Refrigerator against the east wall, door facing -x. Local frame: +z out of the door, +y up,
         so the door texture shows upright. The frame is the centre of the door's front face (what the
         camera sees and stereo measures), not the cabinet's centroid 0.36 m behind it. -->
    <body name="feature_fridge" pos="9.272 3.0 0.9" xyaxes="0 -1 0 0 0 1">
      <geom name="feature_fridge_cabinet" pos="0 0 -0.358" size="0.35 0.9 0.35" material="mat_white_appliance"/>
      <geom name="feature_fridge_door" pos="0 0 -0.004" size="0.345 0.895 0.004" material="mat_fridge_front"/>
      <geom name="feature_fridge_handle_top" pos="-0.29 0.496 0.025" size="0.012 0.12 0.012" material="mat_steel"/>
      <geom name="feature_fridge_handle_bottom" pos="-0.29 0.025 0.025" size="0.012 0.21 0.012" material="mat_steel"/>
    </body>

    <body name="kitchen_counter" pos="9.68 4.65 0">
      <geom name="kitchen_counter_cabinet" pos="0 0 0.43" size="0.3 0.75 0.43" material="mat_cabinet_b"/>
      <geom name="kitchen_counter_gap_1" pos="-0.301 -0.25 0.43" size="0.002 0.004 0.40" material="mat_counter"/>
      <geom name="kitchen_counter_gap_2" pos="-0.301 0.25 0.43" size="0.002 0.004 0.40" material="mat_counter"/>
      <geom name="kitchen_counter_top" pos="-0.02 0 0.88" size="0.32 0.76 0.02" material="mat_counter"/>
      <geom name="kitchen_counter_kettle" type="cylinder" pos="-0.05 0.4 0.99" size="0.08 0.09" material="mat_steel"/>
      <geom name="kitchen_counter_upper" pos="0.12 0 1.85" size="0.18 0.75 0.35" material="mat_cabinet_b"/>
    </body>
    <body name="dining_table" pos="5.95 4.75 0">
      <geom name="dining_table_top" pos="0 0 0.74" size="0.5 0.4 0.02" material="mat_wood"/>
      <geom name="dining_table_leg_1" pos="0.45 0.35 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
      <geom name="dining_table_leg_2" pos="-0.45 0.35 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
      <geom name="dining_table_leg_3" pos="0.45 -0.35 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
      <geom name="dining_table_leg_4" pos="-0.45 -0.35 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
    </body>
    <body name="chair_b_south" pos="5.95 4.08 0">
      <geom name="chair_b_south_seat" pos="0 0 0.45" size="0.2 0.2 0.025" material="mat_wood_light"/>
      <geom name="chair_b_south_back" pos="0 -0.18 0.72" size="0.2 0.02 0.25" material="mat_wood_light"/>
      <geom name="chair_b_south_leg_1" pos="0.17 0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
      <geom name="chair_b_south_leg_2" pos="-0.17 0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
      <geom name="chair_b_south_leg_3" pos="0.17 -0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
      <geom name="chair_b_south_leg_4" pos="-0.17 -0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
    </body>
    <body name="chair_b_north" pos="5.95 5.45 0">
      <geom name="chair_b_north_seat" pos="0 0 0.45" size="0.2 0.2 0.025" material="mat_wood_light"/>
      <geom name="chair_b_north_back" pos="0 0.18 0.72" size="0.2 0.02 0.25" material="mat_wood_light"/>
      <geom name="chair_b_north_leg_1" pos="0.17 0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
      <geom name="chair_b_north_leg_2" pos="-0.17 0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
      <geom name="chair_b_north_leg_3" pos="0.17 -0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
      <geom name="chair_b_north_leg_4" pos="-0.17 -0.17 0.21" size="0.015 0.015 0.21" material="mat_wood_dark"/>
    </body>
    <body name="trash_bin" pos="9.65 0.35 0">
      <geom name="trash_bin_can" type="cylinder" pos="0 0 0.25" size="0.17 0.25" material="mat_steel"/>
    </body>

    <!-- ===================== Room C: study, x 0-10, y 6.05-10 ===================== -->
    <body name="feature_landscape" pos="7.5 9.992 1.2" xyaxes="1 0 0 0 0 1">  <!-- north wall, faces -y -->
      <geom name="feature_landscape_print" size="0.5 0.325 0.006" material="mat_landscape"/>
    </body>
    <body name="feature_concert" pos="9.992 8.8 1.2" xyaxes="0 -1 0 0 0 1">  <!-- east wall, faces -x -->
      <geom name="feature_concert_print" size="0.3 0.425 0.006" material="mat_concert"/>
    </body>
    <body name="feature_chess" pos="0.008 9.2 1.2" xyaxes="0 1 0 0 0 1">  <!-- west wall, faces +x -->
      <geom name="feature_chess_print" size="0.35 0.35 0.006" material="mat_chess"/>
    </body>
    <body name="feature_botanical" pos="1.0 6.058 1.2" xyaxes="-1 0 0 0 0 1">  <!-- wall y=6, faces +y -->
      <geom name="feature_botanical_print" size="0.3 0.4 0.006" material="mat_botanical"/>
    </body>

    <!-- Books standing on a table against the west wall, spines facing +x; the table is not part
         of the feature. The body frame is the centre of the books' visible face (the spines, x = 0.56),
         at the middle of the row in y and z: what the camera sees and stereo measures. -->
    <body name="book_table" pos="0.35 7.8 0">
      <geom name="book_table_top" pos="0 0 0.74" size="0.3 0.7 0.02" material="mat_wood"/>
      <geom name="book_table_leg_1" pos="0.26 0.66 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
      <geom name="book_table_leg_2" pos="-0.26 0.66 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
      <geom name="book_table_leg_3" pos="0.26 -0.66 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
      <geom name="book_table_leg_4" pos="-0.26 -0.66 0.36" size="0.025 0.025 0.36" material="mat_wood_dark"/>
    </body>
    <body name="feature_books" pos="0.560 7.684 0.910">
      <geom name="books_b00" type="box" pos="-0.0952 -0.3620 -0.0150" size="0.0950 0.0225 0.1350" rgba="0.62 0.10 0.10 1" material="mat_book"/>
      <geom name="books_b00_band_top" type="box" pos="0.0008 -0.3620 0.0714" size="0.0015 0.0191 0.0120" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b00_label" type="box" pos="0.0008 -0.3620 -0.0285" size="0.0015 0.0158 0.0486" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b01" type="box" pos="-0.0852 -0.3215 -0.0300" size="0.0850 0.0150 0.1200" rgba="0.10 0.25 0.55 1" material="mat_book"/>
      <geom name="books_b01_band_top" type="box" pos="0.0008 -0.3215 0.0468" size="0.0015 0.0127 0.0120" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b01_label" type="box" pos="0.0008 -0.3215 -0.0420" size="0.0015 0.0105 0.0432" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b02" type="box" pos="-0.1052 -0.2760 -0.0050" size="0.1050 0.0275 0.1450" rgba="0.12 0.42 0.20 1" material="mat_book"/>
      <geom name="books_b02_band_top" type="box" pos="0.0008 -0.2760 0.0878" size="0.0015 0.0234 0.0120" rgba="0.10 0.10 0.10 1" material="mat_book"/>
      <geom name="books_b02_label" type="box" pos="0.0008 -0.2760 -0.0195" size="0.0015 0.0192 0.0522" rgba="0.10 0.10 0.10 1" material="mat_book"/>
      <geom name="books_b03" type="box" pos="-0.0802 -0.2280 -0.0400" size="0.0800 0.0175 0.1100" rgba="0.85 0.65 0.10 1" material="mat_book"/>
      <geom name="books_b03_band_top" type="box" pos="0.0008 -0.2280 0.0304" size="0.0015 0.0149 0.0120" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b03_label" type="box" pos="0.0008 -0.2280 -0.0510" size="0.0015 0.0123 0.0396" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b04" type="box" pos="-0.0902 -0.1875 -0.0200" size="0.0900 0.0200 0.1300" rgba="0.15 0.15 0.15 1" material="mat_book"/>
      <geom name="books_b04_band_top" type="box" pos="0.0008 -0.1875 0.0632" size="0.0015 0.0170 0.0120" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b04_label" type="box" pos="0.0008 -0.1875 -0.0330" size="0.0015 0.0140 0.0468" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b05" type="box" pos="-0.0752 -0.1505 -0.0500" size="0.0750 0.0140 0.1000" rgba="0.80 0.35 0.10 1" material="mat_book"/>
      <geom name="books_b05_band_top" type="box" pos="0.0008 -0.1505 0.0140" size="0.0015 0.0119 0.0120" rgba="0.10 0.10 0.10 1" material="mat_book"/>
      <geom name="books_b05_label" type="box" pos="0.0008 -0.1505 -0.0600" size="0.0015 0.0098 0.0360" rgba="0.10 0.10 0.10 1" material="mat_book"/>
      <geom name="books_b06" type="box" pos="-0.1002 -0.1085 -0.0100" size="0.1000 0.0250 0.1400" rgba="0.45 0.15 0.45 1" material="mat_book"/>
      <geom name="books_b06_band_top" type="box" pos="0.0008 -0.1085 0.0796" size="0.0015 0.0213 0.0120" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b06_label" type="box" pos="0.0008 -0.1085 -0.0240" size="0.0015 0.0175 0.0504" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b07" type="box" pos="-0.0852 -0.0615 -0.0250" size="0.0850 0.0190 0.1250" rgba="0.05 0.50 0.55 1" material="mat_book"/>
      <geom name="books_b07_band_top" type="box" pos="0.0008 -0.0615 0.0550" size="0.0015 0.0161 0.0120" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b07_label" type="box" pos="0.0008 -0.0615 -0.0375" size="0.0015 0.0133 0.0450" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b08" type="box" pos="-0.0802 -0.0235 -0.0350" size="0.0800 0.0160 0.1150" rgba="0.90 0.88 0.80 1" material="mat_book"/>
      <geom name="books_b08_band_top" type="box" pos="0.0008 -0.0235 0.0386" size="0.0015 0.0136 0.0120" rgba="0.6 0.1 0.1 1" material="mat_book"/>
      <geom name="books_b08_label" type="box" pos="0.0008 -0.0235 -0.0465" size="0.0015 0.0112 0.0414" rgba="0.6 0.1 0.1 1" material="mat_book"/>
      <geom name="books_b09" type="box" pos="-0.1102 0.0255 0.0000" size="0.1100 0.0300 0.1500" rgba="0.35 0.20 0.10 1" material="mat_book"/>
      <geom name="books_b09_band_top" type="box" pos="0.0008 0.0255 0.0960" size="0.0015 0.0255 0.0120" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b09_label" type="box" pos="0.0008 0.0255 -0.0150" size="0.0015 0.0210 0.0540" rgba="0.95 0.85 0.45 1" material="mat_book"/>
      <geom name="books_b10" type="box" pos="-0.0852 0.0765 -0.0300" size="0.0850 0.0180 0.1200" rgba="0.75 0.15 0.35 1" material="mat_book"/>
      <geom name="books_b10_band_top" type="box" pos="0.0008 0.0765 0.0468" size="0.0015 0.0153 0.0120" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b10_label" type="box" pos="0.0008 0.0765 -0.0420" size="0.0015 0.0126 0.0432" rgba="0.95 0.95 0.90 1" material="mat_book"/>
      <geom name="books_b11" type="box" pos="-0.0952 0.1195 -0.0150" size="0.0950 0.0220 0.1350" rgba="0.20 0.35 0.25 1" material="mat_book"/>
      <geom name="books_b11_band_top" type="box" pos="0.0008 0.1195 0.0714" size="0.0015 0.0187 0.0120" rgba="0.10 0.10 0.10 1" material="mat_book"/>
      <geom name="books_b11_label" type="box" pos="0.0008 0.1195 -0.0285" size="0.0015 0.0154 0.0486" rgba="0.10 0.10 0.10 1" material="mat_book"/>
      <geom name="books_s0" type="box" pos="-0.1002 0.2945 -0.1300" size="0.1000 0.0700 0.0200" rgba="0.30 0.30 0.60 1" material="mat_book"/>
      <geom name="books_s1" type="box" pos="-0.1002 0.2945 -0.0950" size="0.0900 0.0650 0.0150" rgba="0.70 0.55 0.20 1" material="mat_book"/>
      <geom name="books_s2" type="box" pos="-0.1302 0.3095 -0.0550" size="0.1100 0.0750 0.0250" rgba="0.55 0.10 0.15 1" material="mat_book"/>
    </body>

    <body name="wardrobe" pos="4.0 9.69 0">
      <geom name="wardrobe_box" pos="0 0 1.0" size="0.6 0.29 1.0" material="mat_wood_light"/>
      <geom name="wardrobe_gap" pos="0 -0.291 1.0" size="0.004 0.002 0.95" material="mat_wood_dark"/>
      <geom name="wardrobe_knob_w" type="sphere" pos="-0.05 -0.30 1.05" size="0.02" material="mat_steel"/>
      <geom name="wardrobe_knob_e" type="sphere" pos="0.05 -0.30 1.05" size="0.02" material="mat_steel"/>
    </body>
    <body name="desk" pos="1.6 9.65 0">
      <geom name="desk_top" pos="0 0 0.74" size="0.6 0.33 0.02" material="mat_wood"/>
      <geom name="desk_side_w" pos="-0.57 0 0.36" size="0.03 0.31 0.36" material="mat_wood"/>
      <geom name="desk_side_e" pos="0.57 0 0.36" size="0.03 0.31 0.36" material="mat_wood"/>
      <geom name="desk_monitor" pos="0 0.12 1.0" size="0.25 0.02 0.16" material="mat_black"/>
      <geom name="desk_monitor_stand" pos="0 0.16 0.8" size="0.03 0.03 0.05" material="mat_black"/>
    </body>
    <body name="desk_chair" pos="1.6 8.95 0">
      <geom name="desk_chair_seat" pos="0 0 0.46" size="0.22 0.22 0.04" material="mat_black"/>
      <geom name="desk_chair_back" pos="0 -0.2 0.72" size="0.2 0.02 0.2" material="mat_black"/>
      <geom name="desk_chair_post" type="cylinder" pos="0 0 0.22" size="0.025 0.2" material="mat_steel"/>
      <geom name="desk_chair_foot" type="cylinder" pos="0 0 0.02" size="0.25 0.02" material="mat_black"/>
    </body>
    <body name="armchair" pos="9.3 6.7 0">
      <geom name="armchair_seat" pos="0 0 0.22" size="0.4 0.4 0.22" material="mat_fabric_chair"/>
      <geom name="armchair_back" pos="0.3 0 0.62" size="0.1 0.4 0.2" material="mat_fabric_chair"/>
      <geom name="armchair_arm_s" pos="-0.05 -0.34 0.52" size="0.35 0.06 0.08" material="mat_fabric_chair"/>
      <geom name="armchair_arm_n" pos="-0.05 0.34 0.52" size="0.35 0.06 0.08" material="mat_fabric_chair"/>
    </body>
    <body name="tv_cabinet" pos="5.0 6.3 0">
      <geom name="tv_cabinet_box" pos="0 0 0.25" size="0.8 0.22 0.25" material="mat_wood_dark"/>
      <geom name="tv_cabinet_tv" pos="0 0 0.9" size="0.55 0.03 0.33" material="mat_black"/>
      <geom name="tv_cabinet_tv_stand" pos="0 0 0.53" size="0.1 0.06 0.03" material="mat_black"/>
    </body>
    <body name="plant_c" pos="9.6 9.6 0">
      <geom name="plant_c_pot" type="cylinder" pos="0 0 0.2" size="0.17 0.2" material="mat_pot"/>
      <geom name="plant_c_leaves_1" type="ellipsoid" pos="0 0 0.72" size="0.25 0.25 0.32" material="mat_leaf"/>
      <geom name="plant_c_leaves_2" type="ellipsoid" pos="-0.06 -0.05 0.98" size="0.16 0.16 0.22" material="mat_leaf_light"/>
      <geom name="plant_c_leaves_3" type="ellipsoid" pos="0.07 0.06 0.85" size="0.18 0.14 0.2" material="mat_leaf_light"/>
    </body>
  </worldbody>
</mujoco>
