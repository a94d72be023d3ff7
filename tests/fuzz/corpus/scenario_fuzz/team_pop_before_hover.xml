<?xml version="1.0"?>
<!-- The default team scenario (sim/scenarios/mbzirc2020_team.xml, then with a fixed 3 m/s
     wind) found on seed 15: uav1
     reaches its first balloon at 51 s without having hovered once. With only the hover tilt
     to tell the wind it knew none, came at the balloon from upwind, and the pole, freed by
     the pop, sprang back into it 0.4 s later (a crash). The tilt in steady flight tells the
     wind now, so the approach comes from downwind.
     Format: sim/SCENARIO_FORMAT.md Now flown on seeds 1..5, where the situation
     may or may not recur: what must hold holds on every seed. -->
<scenario name="team_pop_before_hover" seed="15" step_ms="2" time_limit_s="900">
  <arena length_m="100" width_m="40" height_m="20">
    <takeoff_zone x_m="2" y_m="15" length_m="10" width_m="10"/>
  </arena>
  <wind speed_m_s="3" direction_deg="60" gust_std_m_s="1.0" vertical_gust_std_m_s="0.4"
        gust_length_m="30"/>
  <balloons count="5" colour="#1ea03c" diameter_m="0.45" min_height_m="2.2" max_height_m="4.0"
            margin_m="8" min_separation_m="8"/>
  <uav name="uav" count="3" spacing_m="4.5" x_m="7" y_m="15.5" z_m="0.3" yaw_deg="0">
    <camera name="forward" width_px="640" height_px="480" hfov_deg="90" rate_hz="30"
            x_m="0.35" y_m="0" z_m="-0.15" pitch_down_deg="5" stabilised="true"/>
    <camera name="manipulator" width_px="320" height_px="240" hfov_deg="70" rate_hz="15"
            x_m="0.75" y_m="0" z_m="0.06" stabilised="false"/>
    <!-- GNSS with a barometer for height, as a competition M600 flies: decimetres of noise,
         a bias of a few decimetres that drifts over minutes. -->
    <estimator gnss_horizontal_noise_std_m="0.15" gnss_vertical_noise_std_m="0.1"
               gnss_bias_std_m="0.3"/>
    <depth_camera camera="forward"/>
  </uav>
  <comms latency_ms="100" jitter_ms="20" loss="0.05"/>
  <distractor shape="sphere" x_m="30" y_m="8" z_m="0.4" size_m="0.8" colour="white"/>
  <distractor shape="box" x_m="70" y_m="33" z_m="0.5" size_m="1.0" colour="#d04020"/>
  <!-- Measured with the tilt wind estimate and shared sightings: last pop at 66.4 s, all
       landed at 118.3 s. -->
  <!-- Five fixed seeds, none chosen: most runs meet the mission's limits (set by the rules'
       clock, not by a measured run), every run is safe. -->
  <expect seeds="1..5" min_success_rate="0.6" result="success" all_popped_by_s="240" max_mission_time_s="440"/>
  <expect seeds="1..5" max_crashes="0" max_geofence_violations="0" min_separation_m="3" max_claim_conflicts="0"/>
</scenario>
