<?xml version="1.0"?>
<!-- The default scenario, sim/scenarios/mbzirc2020.xml, unchanged, flown on the seeds of its
     known failures. Format: sim/SCENARIO_FORMAT.md -->
<scenario name="known_failures" seed="2020" step_ms="2" time_limit_s="900">
  <arena length_m="100" width_m="40" height_m="20">
    <takeoff_zone x_m="2" y_m="15" length_m="10" width_m="10"/>
  </arena>
  <!-- A clear desert day, the sun anywhere from mid-morning to noon. -->
  <lighting sun_azimuth_deg="0..360" sun_elevation_deg="30..70" sun_intensity="1" ambient="0.35"
            sky_zenith="#6ea0e1" sky_horizon="#d7e4f0"/>
  <wind speed_m_s="1..5" direction_deg="0..360" gust_std_m_s="0.5..1.5" vertical_gust_std_m_s="0.4"
        gust_length_m="30"/>
  <balloons count="5" colour="#1ea03c" diameter_m="0.45" min_height_m="2.2" max_height_m="4.0"
            margin_m="8" min_separation_m="8" stiffness_Nm_per_rad="12..24"/>
  <uav name="uav1" x_m="7" y_m="20" z_m="0.3" yaw_deg="0">
    <camera name="forward" width_px="640" height_px="480" hfov_deg="90" rate_hz="30"
            x_m="0.35" y_m="0" z_m="-0.15" pitch_down_deg="5" stabilised="true"/>
    <camera name="manipulator" width_px="320" height_px="240" hfov_deg="70" rate_hz="15"
            x_m="0.75" y_m="0" z_m="0.06" stabilised="false"/>
    <!-- A competition M600: GNSS with decimetres of noise (barometer-grade in height), a
         bias of a few decimetres that walks (0.6 m more over 15 minutes); the pose reaches
         the mission 30 ms late, as DJI's OSDK delivers it. -->
    <estimator gnss_horizontal_noise_std_m="0.15" gnss_vertical_noise_std_m="0.1"
               gnss_bias_std_m="0.3" gnss_bias_random_walk_m_sqrt_s="0.02" latency_ms="30"/>
    <!-- A RealSense D435 registered to the forward camera (sim/SCENARIO_FORMAT.md). -->
    <depth_camera camera="forward" width_px="212" height_px="120" hfov_deg="87" vfov_deg="58"
                  rate_hz="15" latency_ms="30" min_depth_m="0.28" max_depth_m="10"/>
  </uav>
  <distractor shape="sphere" x_m="30" y_m="8" z_m="0.4" size_m="0.8" colour="white"/>
  <distractor shape="box" x_m="70" y_m="33" z_m="0.5" size_m="1.0" colour="#d04020"/>
  <!-- Clutter in the balloons' own green, so colour alone does not tell them apart. Round
       green things stand only where the rules put no balloon (a balloon is centred 2 to 4 m
       up, on a pole, inside the nets): a ball lying on the ground inside the arena, and one
       on a post 4 m behind the east net. Not round: a bin, a sign board, a crate. -->
  <distractor shape="sphere" x_m="40" y_m="30" z_m="0.25" size_m="0.5" colour="#1ea03c"/>
  <distractor shape="sphere" x_m="104" y_m="18" z_m="3.0" size_m="0.45" colour="#1ea03c"/>
  <distractor shape="cylinder" x_m="60" y_m="4" size_m="0.6" height_m="0.9" colour="#1ea03c"/>
  <distractor shape="panel" x_m="25" y_m="37" size_m="1.5" height_m="1.0" yaw_deg="-90"
              colour="#1ea03c"/>
  <distractor shape="box" x_m="85" y_m="12" size_m="0.8" height_m="0.6" colour="#2a8a3a"/>
  <!-- The seeds whose failures were found and fixed (issue 15): each crashed, or left a pop
       unbelieved, on the code of its day. Picked because they failed, not to pass: every one
       must now be crash-free and pop all five within the rules' clock.
         9022   the spike pushed a balloon swaying away from it, then its pole sprang back
         10053  came in from upwind in a 3.7 m/s wind before the wind's direction was known
         11006  came in from upwind in a 4.5 m/s wind the estimate read as 3.0
         11141  clutter under a popped balloon's spot unconfirmed the pop; searching on to the
                time limit, it met a pole placed 750 s earlier by an estimate that had drifted
         11197  a look back missed a balloon merged with another behind it: a miss believed
                popped (found on this stop's own changes)
         12092  a track slid 1.6 m off its balloon, that spot was believed popped, then the
                balloon itself: five pops believed, four made, the mission went home
         12162  two balloons 2.2 m up were seen lower than balloon_min_height_m through a GNSS
                height 0.7-1.3 m low, and taken for clutter: never popped (heights are now
                judged above the ground where the first pose put it)
         12169  a pop never confirmed (the look back stuck above a pole), its belief refuted by
                the background seen through: no pole kept, met 160 s later
         13136  a balloon popped by accident while aligning on it, its belief refuted: met its
                bare pole 340 s later -->
  <expect seeds="9022,10053,11006,11141,11197,12092,12162,12169,13136" max_crashes="0"
          max_geofence_violations="0"
          result="success" all_popped_by_s="420"/>
</scenario>
