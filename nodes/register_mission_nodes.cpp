#include "nodes/register_mission_nodes.hpp"

#include "nodes/leaves/align_to_target.hpp"
#include "nodes/leaves/approach_while_in_frame.hpp"
#include "nodes/leaves/area_searched.hpp"
#include "nodes/leaves/assigned_area.hpp"
#include "nodes/leaves/balloon_in_view.hpp"
#include "nodes/leaves/balloons_remaining.hpp"
#include "nodes/leaves/change_course.hpp"
#include "nodes/leaves/claim_target.hpp"
#include "nodes/leaves/confirm_popped.hpp"
#include "nodes/leaves/fly_through.hpp"
#include "nodes/leaves/geofence_ok.hpp"
#include "nodes/leaves/land.hpp"
#include "nodes/leaves/mark_popped.hpp"
#include "nodes/leaves/release_target.hpp"
#include "nodes/leaves/return_home.hpp"
#include "nodes/leaves/revisit.hpp"
#include "nodes/leaves/search_area.hpp"
#include "nodes/leaves/select_route_target.hpp"
#include "nodes/leaves/select_target.hpp"
#include "nodes/leaves/take_off.hpp"
#include "nodes/leaves/time_remaining.hpp"

namespace talon::nodes {

void RegisterMissionNodes(bt::NodeFactory& factory) {
  factory.Register<AlignToTarget>("AlignToTarget");
  factory.Register<ApproachWhileInFrame>("ApproachWhileInFrame");
  factory.Register<AreaSearched>("AreaSearched");
  factory.Register<AssignedArea>("AssignedArea");
  factory.Register<BalloonInView>("BalloonInView");
  factory.Register<BalloonsRemaining>("BalloonsRemaining");
  factory.Register<ChangeCourse>("ChangeCourse");
  factory.Register<ClaimTarget>("ClaimTarget");
  factory.Register<ConfirmPopped>("ConfirmPopped");
  factory.Register<FlyThrough>("FlyThrough");
  factory.Register<GeofenceOK>("GeofenceOK");
  factory.Register<Land>("Land");
  factory.Register<MarkPopped>("MarkPopped");
  factory.Register<ReleaseTarget>("ReleaseTarget");
  factory.Register<ReturnHome>("ReturnHome");
  factory.Register<Revisit>("Revisit");
  factory.Register<SearchArea>("SearchArea");
  factory.Register<SelectRouteTarget>("SelectRouteTarget");
  factory.Register<SelectTarget>("SelectTarget");
  factory.Register<TakeOff>("TakeOff");
  factory.Register<TimeRemaining>("TimeRemaining");
}

}  // namespace talon::nodes
