#include "hairgan/render/views.h"

#include <cmath>
#include <sstream>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"

namespace hairgan {

namespace {
const char* const kViewNames[] = {"front", "left", "back", "right"};
}

std::string ViewName(View view) { return kViewNames[static_cast<int>(view)]; }

View ParseView(const std::string& name) {
  for (int i = 0; i < 4; ++i) {
    if (name == kViewNames[i]) return static_cast<View>(i);
  }
  throw InvalidArgument("unknown view '" + name + "' (known: front, left, back, right)");
}

std::vector<View> ParseViews(const std::string& comma_list) {
  std::vector<View> views;
  std::stringstream stream(comma_list);
  std::string item;
  while (std::getline(stream, item, ',')) views.push_back(ParseView(item));
  CheckArgument(!views.empty(), "empty list of views (known: front, left, back, right)");
  return views;
}

double ViewYawDegrees(View view) {
  switch (view) {
    case View::kFront:
      return 0.0;
    case View::kLeft:
      return -90.0;
    case View::kBack:
      return 180.0;
    case View::kRight:
      return 90.0;
  }
  throw InvalidArgument("unknown view " + std::to_string(static_cast<int>(view)));
}

Eigen::Isometry3d YawAboutBoxCenter(double yaw_degrees) {
  Eigen::Vector3d axis_point = ModelBox::Center();
  const Eigen::AngleAxisd rotation(yaw_degrees * M_PI / 180.0, Eigen::Vector3d::UnitY());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(axis_point).rotate(rotation).translate(-axis_point);
  return t;
}

Eigen::Isometry3d ViewTransform(View view) { return YawAboutBoxCenter(ViewYawDegrees(view)); }

HairModel TransformHair(const HairModel& hair, const Eigen::Isometry3d& transform) {
  HairModel out;
  out.strands.resize(hair.strands.size());
  const Eigen::Matrix3f r = transform.linear().cast<float>();
  const Eigen::Vector3f t = transform.translation().cast<float>();
  for (size_t i = 0; i < hair.strands.size(); ++i) {
    const Strand& in = hair.strands[i];
    Strand& s = out.strands[i];
    s.resize(in.size());
    for (size_t k = 0; k < in.size(); ++k) s[k] = r * in[k] + t;
  }
  return out;
}

TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& transform) {
  TriangleMesh out;
  out.faces = mesh.faces;
  out.vertices.reserve(mesh.vertices.size());
  const Eigen::Matrix3f r = transform.linear().cast<float>();
  const Eigen::Vector3f t = transform.translation().cast<float>();
  for (const Eigen::Vector3f& v : mesh.vertices) out.vertices.push_back(r * v + t);
  return out;
}

std::vector<RenderResult> RenderViews(const RenderOptions& options, const HairModel& hair,
                                      const TriangleMesh* bust_mesh,
                                      const std::vector<View>& views) {
  options.Check();
  std::vector<RenderResult> results;
  for (const View view : views) {
    const Eigen::Isometry3d transform = ViewTransform(view);
    RenderOptions o = options;
    o.head_center = transform * options.head_center;
    const HairModel turned = TransformHair(hair, transform);
    if (bust_mesh != nullptr) {
      const TriangleMesh mesh = TransformMesh(*bust_mesh, transform);
      results.push_back(RenderStrands(o, turned, &mesh));
    } else {
      results.push_back(RenderStrands(o, turned));
    }
  }
  return results;
}

std::vector<RenderResult> RenderViews(const RenderOptions& options, const HairModel& hair,
                                      const Bust* bust, const std::vector<View>& views) {
  if (bust == nullptr)
    return RenderViews(options, hair, static_cast<const TriangleMesh*>(nullptr), views);
  const TriangleMesh mesh = bust->Mesh();
  return RenderViews(options, hair, &mesh, views);
}

}  // namespace hairgan
