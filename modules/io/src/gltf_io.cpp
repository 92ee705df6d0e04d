#include <pcl/kinematics/io/gltf_io.h>

#include "skeleton_animation.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/text_file.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

// glTF 2.0 enumerations.
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

/** The binary buffer and the JSON that describes its pieces. */
class GltfBuffer
{
public:
  /** Appends \a values as a buffer view and an accessor of \a type ("SCALAR", "VEC3", ...);
    * returns the accessor's index. \a target 0: none (animation data, matrices). */
  template <typename T>
  int
  add (const std::vector<T>& values, int component_type, const std::string& type, int components, int target,
       bool bounds = false)
  {
    while (bytes_.size () % 4 != 0)
      bytes_.push_back (0);
    const std::size_t offset = bytes_.size ();
    bytes_.resize (offset + values.size () * sizeof (T));
    std::memcpy (bytes_.data () + offset, values.data (), values.size () * sizeof (T));
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size () * sizeof (T)}};
    if (target != 0)
      view["target"] = target;
    views_.push_back (view);
    nlohmann::json accessor = {{"bufferView", views_.size () - 1},
                               {"componentType", component_type},
                               {"count", values.size () / static_cast<std::size_t> (components)},
                               {"type", type}};
    if (bounds)  // required for positions and animation inputs
    {
      std::vector<double> low (static_cast<std::size_t> (components), std::numeric_limits<double>::infinity ());
      std::vector<double> high (static_cast<std::size_t> (components), -std::numeric_limits<double>::infinity ());
      for (std::size_t i = 0; i < values.size (); ++i)
      {
        const std::size_t c = i % static_cast<std::size_t> (components);
        low[c] = std::min (low[c], static_cast<double> (values[i]));
        high[c] = std::max (high[c], static_cast<double> (values[i]));
      }
      accessor["min"] = low;
      accessor["max"] = high;
    }
    accessors_.push_back (accessor);
    return static_cast<int> (accessors_.size ()) - 1;
  }

  /** Fills the buffer, its views and accessors into \a gltf. */
  void
  writeInto (nlohmann::json& gltf) const
  {
    gltf["buffers"] = {{{"byteLength", bytes_.size ()}, {"uri", "data:application/octet-stream;base64," + base64 ()}}};
    gltf["bufferViews"] = views_;
    gltf["accessors"] = accessors_;
  }

private:
  std::string
  base64 () const
  {
    static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve ((bytes_.size () + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes_.size (); i += 3)
    {
      const std::size_t n = std::min<std::size_t> (3, bytes_.size () - i);
      std::uint32_t chunk = static_cast<std::uint32_t> (bytes_[i]) << 16;
      if (n > 1)
        chunk |= static_cast<std::uint32_t> (bytes_[i + 1]) << 8;
      if (n > 2)
        chunk |= static_cast<std::uint32_t> (bytes_[i + 2]);
      for (std::size_t k = 0; k < 4; ++k)
        out += k <= n ? kDigits[(chunk >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
  }

  std::vector<unsigned char> bytes_;
  nlohmann::json views_ = nlohmann::json::array ();
  nlohmann::json accessors_ = nlohmann::json::array ();
};

double
distanceToSegment (const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm ();
  const double t = length2 > 0.0 ? std::clamp ((p - a).dot (ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm ();
}

/** Per vertex, its \a count nearest bones (rig joints that turn one) and their weights, the
  * inverse fourth power of the distance, normalised; padded with weight 0. */
void
skinningWeights (const SkeletonAnimation& animation, const std::vector<Skeleton::Position>& rest,
                 const TriangleMesh& surface, int count, std::vector<std::uint16_t>& joints, std::vector<float>& weights)
{
  std::vector<int> bones;
  for (std::size_t n = 0; n < animation.joints.size (); ++n)
    if (animation.joints[n].child >= 0)
      bones.push_back (static_cast<int> (n));
  // A vertex on a bone would divide by zero: distances count from a hundredth of the body's size.
  const double floor = 0.01 * surface.boundingBoxDiagonal ();
  std::vector<std::pair<double, int>> nearest;
  for (int v = 0; v < surface.vertexCount (); ++v)
  {
    nearest.clear ();
    for (const int n : bones)
    {
      const RigJoint& bone = animation.joints[n];
      nearest.emplace_back (distanceToSegment (surface.vertex (v), *rest[bone.joint], *rest[bone.child]), n);
    }
    if (nearest.empty ())  // a skeleton of one joint and no bone: the surface follows that joint
      nearest.emplace_back (0.0, 0);
    const std::size_t kept = std::min (nearest.size (), static_cast<std::size_t> (count));
    std::partial_sort (nearest.begin (), nearest.begin () + kept, nearest.end ());
    std::array<double, 4> w{0.0, 0.0, 0.0, 0.0};
    double sum = 0.0;
    for (std::size_t k = 0; k < kept; ++k)
    {
      w[k] = 1.0 / std::pow (nearest[k].first + floor, 4);
      sum += w[k];
    }
    for (std::size_t k = 0; k < 4; ++k)
    {
      joints.push_back (static_cast<std::uint16_t> (k < kept ? nearest[k].second : 0));
      weights.push_back (static_cast<float> (w[k] / sum));
    }
  }
}

std::array<double, 4>
quaternionXyzw (const Eigen::Matrix3d& rotation)
{
  const Eigen::Quaterniond q (rotation);
  return {q.x (), q.y (), q.z (), q.w ()};
}

}  // namespace

std::string
formatGltf (const Skeleton& skeleton, const TriangleMesh& surface, const GltfOptions& options)
{
  if (options.bones_per_vertex < 1 || options.bones_per_vertex > 4)
    throw KinematicsException ("glTF: 1 to 4 bones per vertex, not " + std::to_string (options.bones_per_vertex));
  if (surface.vertexCount () == 0 || surface.faceCount () == 0)
    throw KinematicsException ("glTF: the surface to skin is empty");
  const SkeletonAnimation animation = animateForExport (skeleton, options.frame_time, "glTF");
  if (animation.joints.size () > 65535)
    throw KinematicsException ("glTF: more joints than JOINTS_0 can index");
  const std::vector<Skeleton::Position>& rest = skeleton.positions[animation.rest_frame];
  const int joint_count = static_cast<int> (animation.joints.size ());
  const int frames = skeleton.frameCount ();

  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "pcl_kinematics"}};
  GltfBuffer buffer;

  // The joints: node n is rig joint n; the surface's node comes last.
  nlohmann::json nodes = nlohmann::json::array ();
  std::vector<float> inverse_bind;
  for (const RigJoint& joint : animation.joints)
  {
    const Eigen::Vector3d translation = joint.parent < 0 ? *rest[joint.joint] : joint.offset;
    nlohmann::json node = {{"name", joint.name}, {"translation", {translation.x (), translation.y (), translation.z ()}}};
    if (!joint.children.empty ())
      node["children"] = joint.children;
    nodes.push_back (node);
    // The rest pose turns nothing, so a joint's bind matrix is the translation to it.
    const Eigen::Vector3d at = *rest[joint.joint];
    const Eigen::Matrix4f inverse = Eigen::Affine3d (Eigen::Translation3d (-at)).matrix ().cast<float> ();
    inverse_bind.insert (inverse_bind.end (), inverse.data (), inverse.data () + 16);  // column-major
  }
  nodes.push_back ({{"name", "surface"}, {"mesh", 0}, {"skin", 0}});
  gltf["nodes"] = nodes;
  gltf["scenes"] = {{{"nodes", {0, joint_count}}}};
  gltf["scene"] = 0;
  std::vector<int> skin_joints (static_cast<std::size_t> (joint_count));
  for (int n = 0; n < joint_count; ++n)
    skin_joints[n] = n;
  gltf["skins"] = {{{"joints", skin_joints},
                    {"skeleton", 0},
                    {"inverseBindMatrices", buffer.add (inverse_bind, kFloat, "MAT4", 16, 0)}}};

  // The surface and its weights.
  std::vector<float> positions;
  for (int v = 0; v < surface.vertexCount (); ++v)
    for (int c = 0; c < 3; ++c)
      positions.push_back (static_cast<float> (surface.vertex (v)[c]));
  // The triangles the topology kept: no degenerate or duplicate ones, which viewers flag.
  std::vector<std::uint32_t> indices;
  for (const int f : surface.topology ().validFaces ())
    for (int c = 0; c < 3; ++c)
      indices.push_back (static_cast<std::uint32_t> (surface.faces () (f, c)));
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  skinningWeights (animation, rest, surface, options.bones_per_vertex, joints, weights);
  nlohmann::json attributes = {{"POSITION", buffer.add (positions, kFloat, "VEC3", 3, kArrayBuffer, true)},
                               {"JOINTS_0", buffer.add (joints, kUnsignedShort, "VEC4", 4, kArrayBuffer)},
                               {"WEIGHTS_0", buffer.add (weights, kFloat, "VEC4", 4, kArrayBuffer)}};
  gltf["meshes"] = {{{"name", "surface"},
                     {"primitives",
                      {{{"attributes", attributes},
                        {"indices", buffer.add (indices, kUnsignedInt, "SCALAR", 1, kElementArrayBuffer)}}}}}};

  // The motion: one keyframe per frame; quaternions kept on one side of the sphere so that
  // the interpolation between keyframes takes the short way.
  std::vector<float> times;
  for (int f = 0; f < frames; ++f)
    times.push_back (static_cast<float> (f * options.frame_time));
  const int input = buffer.add (times, kFloat, "SCALAR", 1, 0, true);
  nlohmann::json samplers = nlohmann::json::array ();
  nlohmann::json channels = nlohmann::json::array ();
  const auto addChannel = [&] (int node, const std::string& path, int output) {
    samplers.push_back ({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    channels.push_back ({{"sampler", samplers.size () - 1}, {"target", {{"node", node}, {"path", path}}}});
  };
  std::vector<float> root_positions;
  for (const Eigen::Vector3d& p : animation.root_position)
    for (int c = 0; c < 3; ++c)
      root_positions.push_back (static_cast<float> (p[c]));
  addChannel (0, "translation", buffer.add (root_positions, kFloat, "VEC3", 3, 0));
  for (int n = 0; n < joint_count; ++n)
  {
    std::vector<float> rotations;
    std::array<double, 4> previous{0.0, 0.0, 0.0, 1.0};
    for (int f = 0; f < frames; ++f)
    {
      std::array<double, 4> q = quaternionXyzw (animation.local[f][n]);
      const double dot = q[0] * previous[0] + q[1] * previous[1] + q[2] * previous[2] + q[3] * previous[3];
      for (double& c : q)
        c = dot < 0.0 ? -c : c;
      for (const double c : q)
        rotations.push_back (static_cast<float> (c));
      previous = q;
    }
    addChannel (n, "rotation", buffer.add (rotations, kFloat, "VEC4", 4, 0));
  }
  gltf["animations"] = {{{"name", "motion"}, {"samplers", samplers}, {"channels", channels}}};
  buffer.writeInto (gltf);
  return gltf.dump () + "\n";
}

void
writeGltf (const std::string& path, const Skeleton& skeleton, const TriangleMesh& surface, const GltfOptions& options)
{
  writeTextFile (path, formatGltf (skeleton, surface, options));
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
