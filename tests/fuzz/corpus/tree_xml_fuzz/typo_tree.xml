<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <AlwaysSucess name="ok"/>
      <Script name="bad" code="x := 1 +"/>
    </Sequence>
  </BehaviorTree>
</root>
