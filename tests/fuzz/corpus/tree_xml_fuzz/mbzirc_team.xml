<?xml version="1.0" encoding="UTF-8"?>
<!--
  MBZIRC 2020 Challenge 1, a team: every UAV runs its own instance of this tree with its own
  blackboard. The task manager gives each UAV a Voronoi cell of the search area (strips along
  the lanes); each UAV sweeps its cell, claims a balloon before turning to it (a balloon
  another UAV holds is left alone), intercepts it as the single-UAV tree does, and releases
  the claim when done or beaten. A failed UAV's unswept area reaches the others through
  AssignedArea after their own cells. Separation from the other UAVs and the geofence are
  enforced by the mission loop, whatever the tree asks.
  Fly it: talon run --tree trees/mbzirc_team.xml --scenario sim/scenarios/mbzirc2020_team.xml
  The TreeNodesModel at the end is `talon nodes --palette` for the mission leaves.
-->
<root BTCPP_format="4" main_tree_to_execute="MbzircTeam">
  <BehaviorTree ID="MbzircTeam">
    <Sequence name="mission">
      <TakeOff name="take_off" altitude_m="4.0"/>
      <Fallback name="hunt_then_home">
        <ReactiveSequence name="hunt">
          <GeofenceOK name="inside_fence"/>
          <TimeRemaining name="time_left" min_remaining_s="45"/>
          <!-- Here, not in each round: another UAV may pop the last balloon while this one
               is still sweeping. -->
          <BalloonsRemaining name="balloons_left"/>
          <KeepRunningUntilFailure name="round_loop">
            <Sequence name="round">
              <ReactiveFallback name="engage_or_search">
                <Sequence name="engage">
                  <BalloonInView name="sighted" min_consecutive="3"/>
                  <SelectTarget name="nearest" target="{target}"/>
                  <ClaimTarget name="claim" target="{target}"/>
                  <Fallback name="intercept_or_release">
                    <Sequence name="intercept_and_mark">
                      <RetryUntilSuccessful name="retry" num_attempts="3">
                        <SubTree ID="Intercept" name="intercept" target="{target}"/>
                      </RetryUntilSuccessful>
                      <MarkPopped name="mark" target="{target}"/>
                      <ReleaseTarget name="release_popped"/>
                    </Sequence>
                    <!-- Beaten three times: let another UAV try it. -->
                    <ForceFailure name="give_up">
                      <ReleaseTarget name="release_missed"/>
                    </ForceFailure>
                  </Fallback>
                </Sequence>
                <Sequence name="search_assigned">
                  <AssignedArea name="my_area" area="{area}" area_id="{area_id}"/>
                  <SearchArea name="search" area="{area}" altitude_m="4.0" speed_m_s="2.0"/>
                  <AreaSearched name="area_done" area_id="{area_id}"/>
                </Sequence>
              </ReactiveFallback>
            </Sequence>
          </KeepRunningUntilFailure>
        </ReactiveSequence>
        <AlwaysSuccess name="stop_hunting"/>
      </Fallback>
      <!-- Home above every pole: the scenarios' highest balloon is centred 4 m up
           (max_height_m), its bare pole's top 3.8 m, and the airframe reaches 0.3 m below
           its own centre. -->
      <ReturnHome name="home" altitude_m="5.0"/>
      <Land name="land"/>
    </Sequence>
  </BehaviorTree>

  <!-- One attempt at one balloon: course, yaw, approach, then look again to confirm. -->
  <BehaviorTree ID="Intercept">
    <Sequence name="attempt">
      <ChangeCourse name="course" target="{target}" range_m="8.0"/>
      <AlignToTarget name="align" target="{target}" tolerance_deg="5.0"/>
      <ApproachWhileInFrame name="approach" target="{target}" speed_m_s="2.0"/>
      <Revisit name="revisit" target="{target}" standoff_m="4.0"/>
      <ConfirmPopped name="confirm" target="{target}" frames="15"/>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="Intercept">
      <input_port name="target" type="int">balloon to intercept</input_port>
    </SubTree>
    <Action ID="AlignToTarget">
      <input_port name="target" type="int">the balloon to face</input_port>
      <input_port name="tolerance_deg" type="double" default="5.0">bearing error to accept</input_port>
      <input_port name="timeout_s" type="double" default="10">fail if not aligned by then</input_port>
      <description>Yaw toward the target until the bearing error is under tolerance_deg.</description>
      <MetadataFields>
        <Metadata constraint_tolerance_deg="&gt;= 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="ApproachWhileInFrame">
      <input_port name="target" type="int">the balloon to intercept</input_port>
      <input_port name="speed_m_s" type="double" default="2.0">approach speed</input_port>
      <input_port name="terminal_speed_m_s" type="double" default="0.8">speed over the last metres</input_port>
      <input_port name="close_range_m" type="double" default="3.0">losing the target closer than this ends the approach</input_port>
      <input_port name="pass_range_m" type="double" default="1.5">camera-to-balloon range at which the spike has reached it</input_port>
      <input_port name="contact_range_m" type="double" default="1.75">camera-to-balloon range from which the spike&apos;s tip may be touching it (1.65 m on the default airframe, plus the range&apos;s error)</input_port>
      <input_port name="max_push_s" type="double" default="0.4">this long inside contact_range_m without a pop, the tip is pushing the balloon (it sways away, or the tip glanced): stop, as pass_range_m does, before the pole is loaded enough to spring back into the vehicle</input_port>
      <input_port name="max_below_centre_m" type="double" default="0.12">inside floor_range_m, never fly lower than this below the target&apos;s highest sighting from there: lower, the spike passes under the top of its pole, which rises as a pole bent by the push or the wind straightens</input_port>
      <input_port name="floor_range_m" type="double" default="5.0">horizontal range to the balloon inside which max_below_centre_m applies and its sightings count</input_port>
      <input_port name="aim_above_m" type="double" default="0.12">aim the spike this far above the balloon&apos;s centre, so the body passes over the pole&apos;s top</input_port>
      <input_port name="lost_timeout_s" type="double" default="0.3">out of frame this long is lost</input_port>
      <input_port name="max_off_downwind_deg" type="double" default="100">in a strong wind, fail rather than close in from further round toward upwind than this (the freed pole springs upwind)</input_port>
      <input_port name="strong_wind_m_s" type="double" default="3.0">estimated wind from which max_off_downwind_deg applies</input_port>
      <input_port name="upwind_check_range_m" type="double" default="4.0">horizontal range to the balloon inside which the side it is closed from is checked (the spike&apos;s tip is 1.75 m ahead of the body: the pop is a second or two away)</input_port>
      <input_port name="terminal_margin_m" type="double" default="0.5">terminal_speed_m_s applies from pass_range_m plus this</input_port>
      <input_port name="retreat_speed_m_s" type="double" default="0.5">backing away from a pole the approach would hit, this fast</input_port>
      <input_port name="retreat_climb_m_s" type="double" default="1.0">... and climbing this fast</input_port>
      <input_port name="retreat_s" type="double" default="1.0">... for this long once the approach is over (popped, passed or pushing): a pole freed of its balloon springs upright within a second, often toward the vehicle, whose momentum still carries it on; a single tick&apos;s retreat is undone by the next node&apos;s command</input_port>
      <input_port name="timeout_s" type="double" default="25">fail if the approach takes longer</input_port>
      <description>Fly along the target pixel&apos;s ray while it stays in frame; SUCCESS when it leaves the frame at close range.</description>
      <MetadataFields>
        <Metadata constraint_speed_m_s="&gt; 0"/>
        <Metadata constraint_terminal_speed_m_s="&gt; 0"/>
        <Metadata constraint_close_range_m="&gt; 0"/>
        <Metadata constraint_pass_range_m="&gt; 0"/>
        <Metadata constraint_contact_range_m="&gt; 0"/>
        <Metadata constraint_max_push_s="&gt; 0"/>
        <Metadata constraint_max_below_centre_m="&gt;= 0"/>
        <Metadata constraint_floor_range_m="&gt;= 0"/>
        <Metadata constraint_lost_timeout_s="&gt; 0"/>
        <Metadata constraint_max_off_downwind_deg="&gt;= 0 and &lt;= 180"/>
        <Metadata constraint_strong_wind_m_s="&gt;= 0"/>
        <Metadata constraint_upwind_check_range_m="&gt; 0"/>
        <Metadata constraint_terminal_margin_m="&gt;= 0"/>
        <Metadata constraint_retreat_speed_m_s="&gt;= 0"/>
        <Metadata constraint_retreat_climb_m_s="&gt;= 0"/>
        <Metadata constraint_retreat_s="&gt;= 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="AreaSearched">
      <input_port name="area_id" type="int">the id AssignedArea wrote</input_port>
      <description>Tell the task manager the assigned area has been swept.</description>
    </Action>
    <Action ID="AssignedArea">
      <output_port name="area" type="string">the area, as polygon text for SearchArea</output_port>
      <output_port name="area_id" type="int">its id, for AreaSearched</output_port>
      <input_port name="timeout_s" type="double" default="10">fail if the task manager gives none by then</input_port>
      <input_port name="alone_sweeps_arena" type="bool" default="false">with the task manager silent, after its own cell sweep the whole search area (a teammate may have failed unseen) rather than its own cell again; with no radio nothing keeps the UAVs apart</input_port>
      <description>Write the area the task manager has given this UAV to search.</description>
      <MetadataFields>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Condition ID="BalloonInView">
      <input_port name="min_consecutive" type="int" default="3">frames a balloon must be seen in a row</input_port>
      <input_port name="max_attempts" type="int" default="6">balloons approached this often are ignored</input_port>
      <input_port name="verify_beyond_m" type="double" default="9.0">a balloon further than this counts only once its place is verified: by the depth camera, or by sightings from places apart (parallax)</input_port>
      <description>A confirmed balloon, not believed popped, is in view.</description>
      <MetadataFields>
        <Metadata constraint_min_consecutive="&gt;= 1"/>
        <Metadata constraint_max_attempts="&gt;= 1"/>
        <Metadata constraint_verify_beyond_m="&gt; 0"/>
      </MetadataFields>
    </Condition>
    <Condition ID="BalloonsRemaining">
      <description>Fewer balloons believed popped than the arena holds.</description>
    </Condition>
    <Action ID="ChangeCourse">
      <input_port name="target" type="int">the balloon to fly toward</input_port>
      <input_port name="range_m" type="double" default="8.0">succeed once it is in view within this range</input_port>
      <input_port name="speed_m_s" type="double" default="2.0">cruise speed</input_port>
      <input_port name="timeout_s" type="double" default="30">fail if it is not in view in range by then</input_port>
      <input_port name="from_downwind" type="bool" default="true">come at it from downwind when the wind is known, so that its pole, freed by the pop, springs away from the vehicle</input_port>
      <input_port name="untold_wind_m_s" type="double" default="1.0">with the wind&apos;s direction not yet told, its best estimate stands for it from this speed (0: never)</input_port>
      <input_port name="standoff_fraction" type="double" default="0.7">stand this fraction of range_m from the balloon</input_port>
      <input_port name="stand_tolerance_m" type="double" default="1.5">within this of the stand-off point counts as standing there</input_port>
      <input_port name="fence_margin_m" type="double" default="1.0">a side whose stand-off point is not this far inside the fence is skipped</input_port>
      <input_port name="alone_in_own_cell" type="bool" default="true">in a team with the task manager silent (the radio gone), a side whose stand-off point lies outside this UAV&apos;s own cell of the plan is skipped as one outside the fence is: the others sweep there unseen</input_port>
      <input_port name="side_step_deg" type="double" default="15">when the fence leaves no stand downwind, the sides tried next step round from downwind by this much, up to across the wind</input_port>
      <input_port name="side_waived_after" type="double" default="0.5">past this fraction of timeout_s any side will do</input_port>
      <input_port name="ghost_after_s" type="double" default="4.0">standing there this long with nothing in view makes the belief a ghost</input_port>
      <input_port name="ghost_penalty_attempts" type="int" default="3">approaches a ghost is charged, so that BalloonInView and SelectTarget give up on it</input_port>
      <input_port name="moderate_wind_m_s" type="double" default="4.0">up to this estimated wind the moderate cone applies</input_port>
      <input_port name="strong_wind_m_s" type="double" default="6.0">from this estimated wind the strong cone applies (between the two, the cone is interpolated)</input_port>
      <input_port name="moderate_side_deg" type="double" default="75">in a moderate wind, an approach may start this far round from the preferred side</input_port>
      <input_port name="moderate_aim_turn_deg" type="double" default="70">in a moderate wind, the aim point turns this far from the preferred side toward the vehicle</input_port>
      <input_port name="strong_side_deg" type="double" default="45">in a strong wind, the approach starts within this of the preferred side</input_port>
      <input_port name="strong_aim_turn_deg" type="double" default="0">in a strong wind, the aim point&apos;s turn toward the vehicle</input_port>
      <description>Fly toward the target until it is in view within range_m.</description>
      <MetadataFields>
        <Metadata constraint_range_m="&gt; 0"/>
        <Metadata constraint_speed_m_s="&gt; 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
        <Metadata constraint_untold_wind_m_s="&gt;= 0"/>
        <Metadata constraint_standoff_fraction="&gt; 0 and &lt;= 1"/>
        <Metadata constraint_stand_tolerance_m="&gt; 0"/>
        <Metadata constraint_fence_margin_m="&gt;= 0"/>
        <Metadata constraint_side_step_deg="&gt; 0 and &lt;= 90"/>
        <Metadata constraint_side_waived_after="&gt;= 0 and &lt;= 1"/>
        <Metadata constraint_ghost_after_s="&gt; 0"/>
        <Metadata constraint_ghost_penalty_attempts="&gt;= 0"/>
        <Metadata constraint_moderate_wind_m_s="&gt;= 0"/>
        <Metadata constraint_strong_wind_m_s="&gt;= 0"/>
        <Metadata constraint_moderate_side_deg="&gt;= 0 and &lt;= 180"/>
        <Metadata constraint_moderate_aim_turn_deg="&gt;= 0 and &lt;= 180"/>
        <Metadata constraint_strong_side_deg="&gt;= 0 and &lt;= 180"/>
        <Metadata constraint_strong_aim_turn_deg="&gt;= 0 and &lt;= 180"/>
      </MetadataFields>
    </Action>
    <Action ID="ClaimTarget">
      <input_port name="target" type="int">the balloon to claim</input_port>
      <input_port name="timeout_s" type="double" default="3">fail if the task manager has not answered by then, or by the radio&apos;s measured round trip when that is longer</input_port>
      <input_port name="max_wait_s" type="double" default="10">never wait longer than this for the answer, whatever the radio&apos;s round trip (the UAV holds still while it waits)</input_port>
      <input_port name="take_own_unanswered" type="bool" default="true">unanswered in time (a lossy or late radio), take the balloon anyway when it lies in this UAV&apos;s own area and no other UAV&apos;s claim is heard near it; with the manager already silent, decide so at once</input_port>
      <description>Claim the target from the task manager; SUCCESS when granted, FAILURE when refused.</description>
      <MetadataFields>
        <Metadata constraint_timeout_s="&gt; 0"/>
        <Metadata constraint_max_wait_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="ConfirmPopped">
      <input_port name="target" type="int">the balloon to look for</input_port>
      <input_port name="frames" type="int" default="15">frames with the spot in view to decide</input_port>
      <input_port name="max_seen_frames" type="int" default="2">a balloon seen in more of them than this has survived</input_port>
      <input_port name="gate_m" type="double" default="1.0">a balloon this close to the recorded spot is the target</input_port>
      <input_port name="gate_height_m" type="double" default="0.4">and no further above or below it than this: a balloon on its pole keeps its height (a range error moves a sighting along a near-level ray), clutter lower down does not</input_port>
      <input_port name="use_depth" type="bool" default="true">a surface the depth camera finds at the spot, at the spot&apos;s range (within the gate), is the balloon still there: it sees a balloon the colour detector drops (dark against the sun, or merged with another behind it). And a sighting whose surface the depth camera measures further off than its size, read as a balloon&apos;s, puts it is not the balloon: something larger beyond the spot (a crate, a box); with no valid depth there it still counts</input_port>
      <input_port name="max_tip_miss_m" type="double" default="0.7">fail at once, nothing to confirm, when since the latest approach at the target began the spike&apos;s tip has not come this close to its estimated centre (in 3-D, by the vehicle&apos;s estimate): a target that vanished from the view without it was clutter or a ghost that dropped out, not a pop, and counted popped it would end the hunt a balloon short. The balloon&apos;s radius (0.225 m) and its estimate&apos;s error</input_port>
      <input_port name="timeout_s" type="double" default="8">fail if the spot cannot be watched by then</input_port>
      <description>Look at the target&apos;s spot for a number of frames; SUCCESS if no balloon is there and the spike&apos;s tip came near it.</description>
      <MetadataFields>
        <Metadata constraint_frames="&gt;= 1"/>
        <Metadata constraint_max_seen_frames="&gt;= 0"/>
        <Metadata constraint_gate_m="&gt;= 0"/>
        <Metadata constraint_gate_height_m="&gt;= 0"/>
        <Metadata constraint_max_tip_miss_m="&gt;= 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="FlyThrough">
      <input_port name="target" type="int">the balloon to fly through</input_port>
      <input_port name="speed_m_s" type="double" default="2.5">speed along the line, until brake_m_s2 slows it to through_speed_m_s (held through the balloon with brake_m_s2 0)</input_port>
      <input_port name="aim_above_m" type="double" default="0.0">aim the spike&apos;s tip this far above the balloon&apos;s centre (a pull_up_before_m further out than the balloon&apos;s radius lifts it more by the touch)</input_port>
      <input_port name="commit_distance_m" type="double" default="1.0">the tip this close to the aim point (horizontally), the line is frozen: the camera loses the balloon close in, and its gates no longer apply</input_port>
      <input_port name="max_below_aim_m" type="double" default="0.2">the tip further below the aim point than this where the line is frozen aborts: the spike would pass under the balloon (0.225 m in radius) into its pole. Above it, the tip passes over the top and the climb clears the pole: a miss that Revisit and ConfirmPopped tell, not an abort</input_port>
      <input_port name="cross_track_gain_per_s" type="double" default="2.0">once the line is frozen, the tip&apos;s distance off it is closed with this gain: the wind pushes the vehicle off in the last metre</input_port>
      <input_port name="height_gain_per_s" type="double" default="2.0">until the climb, the tip&apos;s height is held on the aim point&apos;s with this gain: the line is flown level, for a vehicle still sinking when it passes the balloon cannot climb over the pole in time</input_port>
      <input_port name="max_descent_m_s" type="double" default="1.0">the height hold descends no faster than this (and climbs no faster than climb_m_s)</input_port>
      <input_port name="pull_up_before_m" type="double" default="0.5">the climb starts when the tip is this far short of the aim point along the line (0: as it reaches the centre). A climb builds up slowly (2 m/s2 at most on the default airframe, 0.15 m in its first 0.4 s) and the freed pole&apos;s top is back at its full height, higher than the leaning balloon was, within half a second of the pop: started half a metre out, the climb is under way as the tip meets the balloon&apos;s skin. Braked, the airframe stops short of the pole and the climb lifts it clear of the pole&apos;s top; with brake_m_s2 0 it must rise over the pole, 1 m or more gives it the time</input_port>
      <input_port name="climb_m_s" type="double" default="2.0">climb rate from the pull-up on, so that the airframe clears the pole&apos;s top as the freed pole springs upright; also the height hold&apos;s fastest climb</input_port>
      <input_port name="climb_height_m" type="double" default="1.0">the climb stops with the tip this far above the aim point: the pole&apos;s top is about 0.25 m under the balloon&apos;s centre and the airframe 0.3 m deep under the spike</input_port>
      <input_port name="overshoot_m" type="double" default="0.3">fly on this far past the aim point (the tip&apos;s horizontal distance) before succeeding, so the tip passes through the balloon (0.225 m in radius); braked, the tip stops here, the airframe&apos;s front (1 m behind the tip) 0.7 m short of where the balloon was, room for a leaning pole that springs upright as it is freed. A dash whose end could not stop inside the geofence is not flown</input_port>
      <input_port name="through_speed_m_s" type="double" default="1.1">the tip&apos;s speed from steady_before_m short of the aim point to it, unless the stop at overshoot_m asks for less (from sqrt(2 x brake_m_s2 x overshoot_m) at the aim point, 1.1 m/s by default): steady, so the body is level as the tip meets the balloon (the tip is held at the aim point&apos;s height as it stands with the body level; a braking pitch would lift it 1.75 m ahead). A balloon bursts above 0.4 m/s</input_port>
      <input_port name="steady_before_m" type="double" default="1.0">through_speed_m_s is reached this far short of the aim point</input_port>
      <input_port name="brake_m_s2" type="double" default="2.0">deceleration from speed_m_s to through_speed_m_s, and from it to the stop at overshoot_m past the aim point, so the airframe never reaches the pole. 0: no braking, the CTU dash at speed_m_s through the balloon and over its pole (then pull_up_before_m 1 m or more)</input_port>
      <input_port name="max_heading_error_deg" type="double" default="30">until the line is frozen, a heading (the yaw, against the bearing from the body) or a course (the velocity, against the bearing from the tip, which the line is flown along) further than this from the target aborts the attack</input_port>
      <input_port name="course_settle_s" type="double" default="1.0">the course is judged only this long after the start: the vehicle may still be moving as the node before left it</input_port>
      <input_port name="min_course_speed_m_s" type="double" default="0.5">the course is judged only at this horizontal speed or more</input_port>
      <input_port name="min_inside_arena_m" type="double" default="1.0">a target believed outside the arena, or closer to its nets than this, aborts the attack: a detection beyond the nets</input_port>
      <input_port name="max_wind_m_s" type="double" default="2.0">with the estimated wind this strong or more the attack is not started (FAILURE): the pole it bends springs back further and higher than the climb clears; a Fallback to ApproachWhileInFrame takes such a balloon (0: any wind)</input_port>
      <input_port name="lost_timeout_s" type="double" default="0.5">out of frame this long before the line is frozen is lost</input_port>
      <input_port name="timeout_s" type="double" default="20">fail if the attack takes longer</input_port>
      <description>Fly the spike through the target&apos;s 3-D estimate at speed, braking to a stop just past it and short of its pole; abort on a heading error or a target outside the arena.</description>
      <MetadataFields>
        <Metadata constraint_speed_m_s="&gt; 0"/>
        <Metadata constraint_aim_above_m="&gt;= -1 and &lt;= 1"/>
        <Metadata constraint_commit_distance_m="&gt; 0"/>
        <Metadata constraint_max_below_aim_m="&gt; 0"/>
        <Metadata constraint_cross_track_gain_per_s="&gt;= 0"/>
        <Metadata constraint_height_gain_per_s="&gt; 0"/>
        <Metadata constraint_max_descent_m_s="&gt; 0"/>
        <Metadata constraint_pull_up_before_m="&gt;= 0"/>
        <Metadata constraint_climb_m_s="&gt;= 0"/>
        <Metadata constraint_climb_height_m="&gt;= 0"/>
        <Metadata constraint_overshoot_m="&gt;= 0"/>
        <Metadata constraint_through_speed_m_s="&gt; 0"/>
        <Metadata constraint_steady_before_m="&gt;= 0"/>
        <Metadata constraint_brake_m_s2="&gt;= 0"/>
        <Metadata constraint_max_heading_error_deg="&gt;= 0 and &lt;= 180"/>
        <Metadata constraint_course_settle_s="&gt;= 0"/>
        <Metadata constraint_min_course_speed_m_s="&gt;= 0"/>
        <Metadata constraint_min_inside_arena_m="&gt;= -10 and &lt;= 20"/>
        <Metadata constraint_max_wind_m_s="&gt;= 0"/>
        <Metadata constraint_lost_timeout_s="&gt; 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Condition ID="GeofenceOK">
      <description>The vehicle is inside the geofence.</description>
    </Condition>
    <Action ID="Land">
      <input_port name="descent_m_s" type="double" default="0.6">vertical speed down</input_port>
      <input_port name="touchdown_height_m" type="double" default="1.5">highest the estimate may read on the ground (GNSS error)</input_port>
      <input_port name="touchdown_rise_m" type="double" default="1.2">when the mission started on the ground (its first estimate no higher than touchdown_height_m), the estimate may also read up to this above that first reading on the ground: the GNSS bias walks less than that in a mission, but may exceed touchdown_height_m outright</input_port>
      <input_port name="settle_s" type="double" default="1.0">time standing still that counts as landed</input_port>
      <input_port name="timeout_s" type="double" default="60">fail if not landed by then</input_port>
      <description>Descend in place; SUCCESS once settled on the ground.</description>
      <MetadataFields>
        <Metadata constraint_descent_m_s="&gt; 0"/>
        <Metadata constraint_touchdown_height_m="&gt; 0"/>
        <Metadata constraint_touchdown_rise_m="&gt;= 0"/>
        <Metadata constraint_settle_s="&gt;= 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="MarkPopped">
      <input_port name="target" type="int">the balloon to mark as popped</input_port>
      <description>Mark the target as believed popped.</description>
    </Action>
    <Action ID="ReleaseTarget">
      <description>Give up the claim on the target so another UAV may take it.</description>
    </Action>
    <Action ID="ReturnHome">
      <input_port name="altitude_m" type="double" default="5.0">height to fly home at: above every pole on the way (the scenarios&apos; highest balloon is centred 4 m up, its bare pole&apos;s top 3.8 m, and the airframe reaches 0.3 m below its own centre; the rules allow up to 5 m)</input_port>
      <input_port name="speed_m_s" type="double" default="2.0">cruise speed</input_port>
      <input_port name="tolerance_m" type="double" default="0.5">succeed this close to home</input_port>
      <input_port name="timeout_s" type="double" default="120">fail if not home by then</input_port>
      <input_port name="climb_speed_m_s" type="double" default="1.0">fastest climb or descent toward altitude_m on the way</input_port>
      <input_port name="altitude_gain_per_s" type="double" default="1.0">vertical speed per metre of height error, up to climb_speed_m_s</input_port>
      <description>Fly to above the take-off spot; SUCCESS within tolerance_m.</description>
      <MetadataFields>
        <Metadata constraint_speed_m_s="&gt; 0"/>
        <Metadata constraint_tolerance_m="&gt; 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
        <Metadata constraint_climb_speed_m_s="&gt; 0"/>
        <Metadata constraint_altitude_gain_per_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="Revisit">
      <input_port name="target" type="int">the balloon whose spot to look at again</input_port>
      <input_port name="standoff_m" type="double" default="4.0">viewing distance</input_port>
      <input_port name="speed_m_s" type="double" default="2.0">cruise speed</input_port>
      <input_port name="height_above_m" type="double" default="0.5">look from this much above the balloon, clear of its pole</input_port>
      <input_port name="timeout_s" type="double" default="25">fail if not at the viewpoint by then</input_port>
      <description>Fly to a stand-off viewpoint facing the target&apos;s recorded position.</description>
      <MetadataFields>
        <Metadata constraint_standoff_m="&gt; 0"/>
        <Metadata constraint_speed_m_s="&gt; 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="SearchArea">
      <input_port name="altitude_m" type="double" default="4.0">search altitude</input_port>
      <input_port name="speed_m_s" type="double" default="2.0">search speed</input_port>
      <input_port name="detection_range_m" type="double" default="10.0">range out to which the camera finds a balloon; sets the lanes</input_port>
      <input_port name="area" type="string" default="">polygon &apos;x,y; x,y; ...&apos; in metres; empty: the arena less the search margin</input_port>
      <description>Lawn-mower search of an area; resumes where it left off after an interruption, less the stretch ahead the camera had already covered.</description>
      <MetadataFields>
        <Metadata constraint_speed_m_s="&gt; 0"/>
        <Metadata constraint_detection_range_m="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="SelectRouteTarget">
      <output_port name="target" type="int">the balloon to fly to next (its world-model id)</output_port>
      <input_port name="max_attempts" type="int" default="6">balloons approached this often are skipped</input_port>
      <description>Write the nearest believed balloon not popped to target: the next stop of the route.</description>
      <MetadataFields>
        <Metadata constraint_max_attempts="&gt;= 1"/>
      </MetadataFields>
    </Action>
    <Action ID="SelectTarget">
      <output_port name="target" type="int">the balloon chosen (its world-model id)</output_port>
      <input_port name="min_consecutive" type="int" default="3">frames a balloon must be seen in a row</input_port>
      <input_port name="max_attempts" type="int" default="6">balloons approached this often are ignored</input_port>
      <input_port name="verify_beyond_m" type="double" default="9.0">a balloon further than this counts only once its place is verified: by the depth camera, or by sightings from places apart (parallax)</input_port>
      <description>Write the nearest balloon in view, not believed popped, to target.</description>
      <MetadataFields>
        <Metadata constraint_min_consecutive="&gt;= 1"/>
        <Metadata constraint_max_attempts="&gt;= 1"/>
        <Metadata constraint_verify_beyond_m="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Action ID="TakeOff">
      <input_port name="altitude_m" type="double" default="4.0">climb to this height above the ground</input_port>
      <input_port name="climb_speed_m_s" type="double" default="1.0">vertical speed</input_port>
      <input_port name="tolerance_m" type="double" default="0.2">succeed this close to the altitude</input_port>
      <input_port name="timeout_s" type="double" default="30">fail if not there by then</input_port>
      <description>Climb straight up to altitude_m; SUCCESS within tolerance_m of it.</description>
      <MetadataFields>
        <Metadata constraint_climb_speed_m_s="&gt; 0"/>
        <Metadata constraint_tolerance_m="&gt; 0"/>
        <Metadata constraint_timeout_s="&gt; 0"/>
      </MetadataFields>
    </Action>
    <Condition ID="TimeRemaining">
      <input_port name="min_remaining_s" type="double" default="30">mission time that must remain</input_port>
      <description>At least min_remaining_s of mission time is left.</description>
      <MetadataFields>
        <Metadata constraint_min_remaining_s="&gt;= 0"/>
      </MetadataFields>
    </Condition>
  </TreeNodesModel>
</root>
