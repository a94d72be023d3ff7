<?xml version="1.0"?>
<!-- The default scenario (a copy of sim/scenarios/mbzirc2020.xml), flown with
     trees/fly_through.xml on the seeds where its attack crashed on the code of its day, each
     picked because it failed: every one must now be crash-free and pop all five.
       245, 387  the dash carried the airframe over the pole at 2.5 m/s as the freed pole
                 sprang up in a wind estimated at 1.9 to 2.0 m/s
       132       a braked dash: the nose-up pitch lifted the tip and the height hold, chasing
                 it, sank the airframe under the pole's top
       112       a steady pass after a braked slow-down, the hold still chasing the pitched
                 tip: the level tip, held 0.3 m low, passed under the balloon into its pole
       174, 287, 369  the climb began at the balloon's centre: a leaning pole, freed, was back
                 at its full height within half a second, before the climb had lifted the
                 airframe's box over its top
       473       a track slid off its balloon swaying in a 5.5 m/s wind; the slid belief and
                 the balloon's fresh one, both believed popped, counted as two balloons, and
                 the mission went home with one standing
       654, 985, 1312  a second belief, beside a balloon just popped near the green crate at
                 (85, 12), dropped out of the view as its approach closed in with the spike
                 over a metre off it; the look back found its spot empty and counted a pop, so
                 the hunt ended with one balloon never found
     Format: sim/SCENARIO_FORMAT.md -->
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
  <expect seeds="245,387,132,112,174,287,369,473,654,985,1312" result="success" all_popped_by_s="720"/>
  <expect seeds="245,387,132,112,174,287,369,473,654,985,1312" max_crashes="0" max_geofence_violations="0"/>
</scenario>
