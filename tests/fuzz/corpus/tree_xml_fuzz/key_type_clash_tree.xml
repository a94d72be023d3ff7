<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <SelectTarget name="nearest" target="{target}"/>
      <ChangeCourse name="toward" target="{target}" range_m="{target}"/>
    </Sequence>
  </BehaviorTree>
</root>
