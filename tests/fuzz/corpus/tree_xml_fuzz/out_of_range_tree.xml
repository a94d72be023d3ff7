<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <ChangeCourse name="toward" target="{target}" speed_m_s="-2" timeout_s="{timeout_s}"/>
      <AlignToTarget name="face" target="{target}" tolerance_deg="-5"/>
    </Sequence>
  </BehaviorTree>
</root>
