#include "control/search/plan_svg.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

// Maps world metres to SVG pixels: x east to the right, y north up (SVG's y runs down).
struct Canvas {
  Eigen::Vector2d min_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_W = Eigen::Vector2d::Zero();
  double scale = 8.0;
  double pad_px = 20.0;

  double X(double x_m) const { return pad_px + (x_m - min_W.x()) * scale; }
  double Y(double y_m) const { return pad_px + (max_W.y() - y_m) * scale; }
  double Width() const { return 2.0 * pad_px + (max_W.x() - min_W.x()) * scale; }
  double Height() const { return 2.0 * pad_px + (max_W.y() - min_W.y()) * scale; }
};

void Points(std::ostream& out, const Canvas& canvas, const std::vector<Eigen::Vector2d>& ps) {
  for (const auto& p : ps)
    out << canvas.X(p.x()) << "," << canvas.Y(p.y()) << " ";
}

std::vector<Eigen::Vector2d> Horizontal(const Path& path) {
  std::vector<Eigen::Vector2d> ps;
  for (const auto& p : path.p_W)
    ps.push_back(p.head<2>());
  return ps;
}

// Fits the arena and the paths; a swept band may run off the edge, which is fine.
Canvas FitCanvas(const ConvexPolygon& arena, const std::vector<const SearchPlan*>& plans,
                 double pixels_per_m) {
  TALON_CONTROL_REQUIRE(std::isfinite(pixels_per_m) && pixels_per_m > 0.0,
                        "pixels_per_m must be positive, got " << pixels_per_m);
  TALON_CONTROL_REQUIRE(!plans.empty(), "no plan to draw");
  Canvas canvas;
  canvas.scale = pixels_per_m;
  const Eigen::Vector2d ex = arena.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d ey = arena.ExtentAlong(Eigen::Vector2d::UnitY());
  canvas.min_W = {ex[0], ey[0]};
  canvas.max_W = {ex[1], ey[1]};
  for (const SearchPlan* plan : plans) {
    TALON_CONTROL_REQUIRE(!plan->path.p_W.empty(), "plan has no path to draw");
    for (const auto& p : plan->path.p_W) {
      canvas.min_W = canvas.min_W.cwiseMin(p.head<2>());
      canvas.max_W = canvas.max_W.cwiseMax(p.head<2>());
    }
  }
  return canvas;
}

void OpenSvg(std::ostream& svg, const Canvas& canvas, double caption_px) {
  svg.setf(std::ios::fixed);
  svg.precision(2);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.Width() << "\" height=\""
      << canvas.Height() + caption_px << "\" viewBox=\"0 0 " << canvas.Width() << " "
      << canvas.Height() + caption_px << "\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

// The path as a line, its start green and its end red.
void DrawPath(std::ostream& svg, const Canvas& canvas, const Path& path, const char* colour) {
  svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
  Points(svg, canvas, Horizontal(path));
  svg << "\"/>\n";
  const Eigen::Vector3d& start = path.p_W.front();
  const Eigen::Vector3d& end = path.p_W.back();
  svg << "<circle cx=\"" << canvas.X(start.x()) << "\" cy=\"" << canvas.Y(start.y())
      << "\" r=\"5\" fill=\"green\"/>\n";
  svg << "<circle cx=\"" << canvas.X(end.x()) << "\" cy=\"" << canvas.Y(end.y())
      << "\" r=\"5\" fill=\"red\"/>\n";
}

}  // namespace

std::string RenderPlanSvg(const ConvexPolygon& arena, const SearchPlan& plan, double pixels_per_m) {
  const Canvas canvas = FitCanvas(arena, {&plan}, pixels_per_m);
  const double reach_m = 0.5 * plan.swath_width_m;
  std::ostringstream svg;
  OpenSvg(svg, canvas, 60.0);
  svg << "<polyline fill=\"none\" stroke=\"#9ecae1\" stroke-opacity=\"0.5\" "
         "stroke-linejoin=\"round\" stroke-linecap=\"round\" stroke-width=\""
      << 2.0 * reach_m * canvas.scale << "\" points=\"";
  Points(svg, canvas, Horizontal(plan.path));
  svg << "\"/>\n";
  svg << "<polygon fill=\"none\" stroke=\"black\" stroke-width=\"2\" points=\"";
  Points(svg, canvas, arena.corners_W());
  svg << "\"/>\n";
  svg << "<polygon fill=\"none\" stroke=\"#555\" stroke-dasharray=\"6,4\" points=\"";
  Points(svg, canvas, plan.search_area.corners_W());
  svg << "\"/>\n";
  DrawPath(svg, canvas, plan.path, "#08519c");
  const double text_y = canvas.Height() + 20.0;
  svg << "<text x=\"" << canvas.pad_px << "\" y=\"" << text_y
      << "\" font-family=\"sans-serif\" font-size=\"14\">path " << plan.path_length_m << " m, "
      << plan.lane_count << " lanes " << plan.lane_spacing_m << " m apart, expected "
      << plan.expected_time_s << " s</text>\n";
  svg << "<text x=\"" << canvas.pad_px << "\" y=\"" << text_y + 20.0
      << "\" font-family=\"sans-serif\" font-size=\"14\">covered: search area "
      << 100.0 * plan.covered_fraction_search << " %, arena " << 100.0 * plan.covered_fraction_arena
      << " % (swath " << plan.swath_width_m << " m)</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

namespace {

// One colour per UAV (ColorBrewer Dark2), band and cell in lighter strokes of the same.
constexpr const char* kTeamColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                                        "#66a61e", "#e6ab02", "#a6761d", "#666666"};

}  // namespace

std::string RenderTeamPlanSvg(const ConvexPolygon& arena, const std::vector<SearchPlan>& plans,
                              double pixels_per_m) {
  std::vector<const SearchPlan*> all;
  for (const SearchPlan& plan : plans)
    all.push_back(&plan);
  const Canvas canvas = FitCanvas(arena, all, pixels_per_m);
  std::ostringstream svg;
  OpenSvg(svg, canvas, 20.0 + 20.0 * static_cast<double>(plans.size()));
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const char* colour = kTeamColours[k % std::size(kTeamColours)];
    svg << "<polygon fill=\"" << colour << "\" fill-opacity=\"0.12\" stroke=\"" << colour
        << "\" stroke-dasharray=\"6,4\" points=\"";
    Points(svg, canvas, plans[k].search_area.corners_W());
    svg << "\"/>\n";
    svg << "<polyline fill=\"none\" stroke=\"" << colour
        << "\" stroke-opacity=\"0.2\" stroke-linejoin=\"round\" stroke-linecap=\"round\" "
           "stroke-width=\""
        << plans[k].swath_width_m * canvas.scale << "\" points=\"";
    Points(svg, canvas, Horizontal(plans[k].path));
    svg << "\"/>\n";
  }
  svg << "<polygon fill=\"none\" stroke=\"black\" stroke-width=\"2\" points=\"";
  Points(svg, canvas, arena.corners_W());
  svg << "\"/>\n";
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const char* colour = kTeamColours[k % std::size(kTeamColours)];
    const SearchPlan& plan = plans[k];
    DrawPath(svg, canvas, plan.path, colour);
    svg << "<text x=\"" << canvas.pad_px << "\" y=\"" << canvas.Height() + 20.0 + 20.0 * k
        << "\" font-family=\"sans-serif\" font-size=\"14\" fill=\"" << colour << "\">UAV " << k + 1
        << ": cell " << plan.search_area.Area_m2() << " m^2, path " << plan.path_length_m << " m, "
        << plan.lane_count << " lanes, expected " << plan.expected_time_s << " s</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace talon::control
