<?xml version="1.0"?>
<!-- talon test fixture: a success rate over two seeds says little, so it is refused. -->
<scenario name="rate_over_two_seeds" seed="7" step_ms="2" time_limit_s="20">
  <arena length_m="100" width_m="40" height_m="20">
    <takeoff_zone x_m="2" y_m="15" length_m="10" width_m="10"/>
  </arena>
  <wind speed_m_s="0"/>
  <balloons count="0">
    <balloon x_m="60" y_m="20" height_m="3"/>
  </balloons>
  <uav name="uav1" x_m="7" y_m="20" z_m="0.3"/>
  <expect seeds="1,2" min_success_rate="0.5" max_crashes="0"/>
</scenario>
