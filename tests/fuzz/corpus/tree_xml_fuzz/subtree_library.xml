<root BTCPP_format="4">
  <!-- A library of subtrees to <include>: no main tree, so no verb runs or checks it alone. -->
  <BehaviorTree ID="Hover">
    <AlwaysSuccess name="hover"/>
  </BehaviorTree>
  <BehaviorTree ID="Climb">
    <AlwaysSuccess name="climb"/>
  </BehaviorTree>
</root>
