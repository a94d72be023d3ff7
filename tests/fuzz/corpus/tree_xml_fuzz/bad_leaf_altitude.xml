<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixture: a tree whose take-off asks for a height above the fence's ceiling, so the leaf
     faults on its first tick and the mission must end as tree_failure naming it. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="mission">
      <TakeOff name="take_off" altitude_m="50"/>
      <Land name="land"/>
    </Sequence>
  </BehaviorTree>
</root>
