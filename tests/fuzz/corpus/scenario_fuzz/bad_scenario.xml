<?xml version="1.0"?>
<!-- Fixture: a balloon with a negative diameter. -->
<scenario name="bad">
  <balloons>
    <balloon x_m="50" y_m="20" height_m="3" diameter_m="-1"/>
  </balloons>
</scenario>
