<root BTCPP_format="4" main_tree_to_execute="Mission">
  <!-- Names its main tree, so the library's trees are checked here, through the include. -->
  <include path="subtree_library.xml"/>
  <BehaviorTree ID="Mission">
    <Sequence>
      <SubTree ID="Climb"/>
      <SubTree ID="Hover"/>
    </Sequence>
  </BehaviorTree>
</root>
