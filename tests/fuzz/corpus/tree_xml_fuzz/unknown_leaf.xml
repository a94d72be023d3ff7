<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixture: a tree that needs a node no platform serves. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="mission">
      <TakeOff name="take_off"/>
      <DropPayload name="drop"/>
    </Sequence>
  </BehaviorTree>
</root>
