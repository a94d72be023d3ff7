<?xml version="1.0"?>
<!-- Fixture for talon run's tests: sim/scenarios/mbzirc2020.xml with one balloon listed near
     the first search lane, 1 m/s wind and no distractors, so a whole mission takes seconds. -->
<scenario name="one_balloon" seed="3" step_ms="2" time_limit_s="300">
  <arena length_m="100" width_m="40" height_m="20">
    <takeoff_zone x_m="2" y_m="15" length_m="10" width_m="10"/>
  </arena>
  <wind speed_m_s="1" direction_deg="60" gust_std_m_s="1.0" vertical_gust_std_m_s="0.4"
        gust_length_m="30"/>
  <balloons colour="#1ea03c" diameter_m="0.45">
    <balloon x_m="26" y_m="21" height_m="3.2"/>
  </balloons>
  <uav name="uav1" x_m="7" y_m="20" z_m="0.3" yaw_deg="0">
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
    </scenario>
