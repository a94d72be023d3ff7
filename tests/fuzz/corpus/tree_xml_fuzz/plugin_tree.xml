<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <GripperOpen name="open" width_m="0.1"/>
      <AlwaysSuccess name="done"/>
    </Sequence>
  </BehaviorTree>
</root>
