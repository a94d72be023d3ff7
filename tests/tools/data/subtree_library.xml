<root BTCPP_format="4">
  <!-- A library of subtrees to <include>: no main tree, and that is fine for talon check. -->
  <BehaviorTree ID="Hover">
    <AlwaysSuccess name="hover"/>
  </BehaviorTree>
  <BehaviorTree ID="Climb">
    <AlwaysSuccess name="climb"/>
  </BehaviorTree>
</root>
