<?xml version="1.0" encoding="UTF-8"?>
<!--
  MBZIRC 2020 Challenge 1, one UAV: the reference algorithm of the IISc team.
  Take off; search the arena in a lawn-mower pattern; on a confirmed sighting change course to
  the balloon, align the yaw to it, approach along the pixel's ray while it stays in frame,
  then revisit the spot to confirm the pop; retry up to three times on a miss; resume the
  search where it left off; go home and land when every balloon is down or time runs short.
  The mission leaves are declared in the TreeNodesModel below, so Groot2 shows their ports.
-->
<root BTCPP_format="4" main_tree_to_execute="MbzircSingle">
  <BehaviorTree ID="MbzircSingle">
    <Sequence name="mission">
      <Script name="init" code="popped := 0; balloons_to_pop := 5"/>
      <TakeOff name="take_off" altitude_m="4.0"/>
      <Fallback name="hunt_then_home">
        <ReactiveSequence name="hunt">
          <GeofenceOK name="inside_fence"/>
          <TimeRemaining name="time_left" min_remaining_s="45"/>
          <Sequence name="rounds" _while="popped &lt; balloons_to_pop">
            <KeepRunningUntilFailure name="round_loop">
              <Fallback name="round">
                <!-- A confirmed balloon in view pre-empts the search. -->
                <Sequence name="engage">
                  <BalloonInView name="sighted" min_consecutive="3"/>
                  <SelectTarget name="nearest" target="{target}"/>
                  <RetryUntilSuccessful name="retry" num_attempts="3">
                    <SubTree ID="Intercept" name="intercept" target="{target}"/>
                  </RetryUntilSuccessful>
                  <MarkPopped name="mark" target="{target}"/>
                  <Script name="count" code="popped += 1"/>
                </Sequence>
                <SearchArea name="search" altitude_m="4.0" speed_mps="2.0"/>
              </Fallback>
            </KeepRunningUntilFailure>
          </Sequence>
        </ReactiveSequence>
        <AlwaysSuccess name="stop_hunting"/>
      </Fallback>
      <ReturnHome name="home"/>
      <Land name="land"/>
    </Sequence>
  </BehaviorTree>

  <!-- One attempt at one balloon: course, yaw, approach, then look again to confirm. -->
  <BehaviorTree ID="Intercept">
    <Sequence name="attempt">
      <ChangeCourse name="course" target="{target}" range_m="8.0"/>
      <AlignToTarget name="align" target="{target}" tolerance_deg="5.0"/>
      <ApproachWhileInFrame name="approach" target="{target}" speed_mps="2.0"/>
      <Revisit name="revisit" target="{target}" standoff_m="4.0"/>
      <ConfirmPopped name="confirm" target="{target}" frames="15"/>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="Intercept">
      <input_port name="target" type="int">balloon to intercept</input_port>
    </SubTree>
    <Action ID="TakeOff">
      <input_port name="altitude_m" type="double" default="4.0">climb to this height above ground</input_port>
    </Action>
    <Action ID="Land"/>
    <Action ID="ReturnHome"/>
    <Action ID="SearchArea">
      <input_port name="altitude_m" type="double" default="4.0">search altitude</input_port>
      <input_port name="speed_mps" type="double" default="2.0">search speed</input_port>
    </Action>
    <Condition ID="BalloonInView">
      <input_port name="min_consecutive" type="int" default="3">frames a track must be confirmed in a row</input_port>
    </Condition>
    <Action ID="SelectTarget">
      <output_port name="target" type="int">the nearest balloon not believed popped</output_port>
    </Action>
    <Action ID="ChangeCourse">
      <input_port name="target" type="int">balloon to fly toward</input_port>
      <input_port name="range_m" type="double" default="8.0">succeed once in view within this range</input_port>
    </Action>
    <Action ID="AlignToTarget">
      <input_port name="target" type="int">balloon to face</input_port>
      <input_port name="tolerance_deg" type="double" default="5.0">bearing error to accept</input_port>
    </Action>
    <Action ID="ApproachWhileInFrame">
      <input_port name="target" type="int">balloon to intercept</input_port>
      <input_port name="speed_mps" type="double" default="2.0">approach speed</input_port>
    </Action>
    <Action ID="Revisit">
      <input_port name="target" type="int">balloon whose spot to look at again</input_port>
      <input_port name="standoff_m" type="double" default="4.0">viewing distance</input_port>
    </Action>
    <Condition ID="ConfirmPopped">
      <input_port name="target" type="int">balloon to look for</input_port>
      <input_port name="frames" type="int" default="15">frames without the balloon to confirm</input_port>
    </Condition>
    <Action ID="MarkPopped">
      <input_port name="target" type="int">balloon to mark as popped</input_port>
    </Action>
    <Condition ID="GeofenceOK"/>
    <Condition ID="TimeRemaining">
      <input_port name="min_remaining_s" type="double" default="30">mission time that must remain</input_port>
    </Condition>
  </TreeNodesModel>
</root>
