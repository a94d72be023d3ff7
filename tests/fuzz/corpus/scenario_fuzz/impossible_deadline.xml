<?xml version="1.0"?>
<!-- talon test fixture: no mission pops every balloon within 5 s of take-off. -->
<scenario name="impossible_deadline" seed="7" step_ms="2" time_limit_s="20">
  <arena length_m="100" width_m="40" height_m="20">
    <takeoff_zone x_m="2" y_m="15" length_m="10" width_m="10"/>
  </arena>
  <wind speed_m_s="0"/>
  <balloons count="0">
    <balloon x_m="60" y_m="20" height_m="3"/>
  </balloons>
  <uav name="uav1" x_m="7" y_m="20" z_m="0.3"/>
  <expect all_popped_by_s="5" max_crashes="0"/>
</scenario>
