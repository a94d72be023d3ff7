<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="GripperOpen">
      <input_port name="width_m" type="double" default="0.05">opening width</input_port>
    </Action>
  </TreeNodesModel>
</root>
