// glTF export: the file is decoded here (JSON, base64 buffer, accessors) and the rig is posed
// by linear blend skinning as a viewer would, from the file alone.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/gltf_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace {

std::vector<unsigned char>
decodeBase64 (const std::string& text)
{
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  std::uint32_t chunk = 0;
  int bits = 0;
  for (const char c : text)
  {
    if (c == '=')
      break;
    const std::size_t d = digits.find (c);
    EXPECT_NE (d, std::string::npos) << "not base64: " << c;
    chunk = (chunk << 6) | static_cast<std::uint32_t> (d);
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out.push_back (static_cast<unsigned char> ((chunk >> bits) & 0xff));
    }
  }
  return out;
}

struct DecodedGltf
{
  nlohmann::json json;
  std::vector<unsigned char> buffer;

  /** Accessor \a a's components as doubles, whatever their type. */
  std::vector<double>
  read (int a) const
  {
    const nlohmann::json& accessor = json["accessors"][a];
    const nlohmann::json& view = json["bufferViews"][accessor["bufferView"].get<int> ()];
    const std::size_t offset = view["byteOffset"].get<std::size_t> ();
    const std::string type = accessor["type"];
    const std::size_t components = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    const std::size_t count = accessor["count"].get<std::size_t> () * components;
    const int component_type = accessor["componentType"];
    const std::size_t size = component_type == 5123 ? 2 : 4;
    EXPECT_EQ (view["byteLength"].get<std::size_t> (), count * size);
    EXPECT_LE (offset + count * size, buffer.size ());
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i)
    {
      const unsigned char* at = buffer.data () + offset + i * size;
      if (component_type == 5126)
      {
        float f;
        std::memcpy (&f, at, 4);
        values.push_back (f);
      }
      else if (component_type == 5123)
      {
        std::uint16_t u;
        std::memcpy (&u, at, 2);
        values.push_back (u);
      }
      else
      {
        std::uint32_t u;
        std::memcpy (&u, at, 4);
        values.push_back (u);
      }
    }
    return values;
  }
};

DecodedGltf
decode (const std::string& text)
{
  DecodedGltf gltf;
  gltf.json = nlohmann::json::parse (text);
  const std::string uri = gltf.json["buffers"][0]["uri"];
  const std::string prefix = "data:application/octet-stream;base64,";
  EXPECT_EQ (uri.rfind (prefix, 0), 0u);
  gltf.buffer = decodeBase64 (uri.substr (prefix.size ()));
  EXPECT_EQ (gltf.buffer.size (), gltf.json["buffers"][0]["byteLength"].get<std::size_t> ());
  return gltf;
}

/** The surface posed in frame \a f from the file alone: node transforms from the animation's
  * keyframe f, then linear blend skinning with the inverse bind matrices. */
std::vector<Eigen::Vector3d>
posedSurface (const DecodedGltf& gltf, int f)
{
  const nlohmann::json& nodes = gltf.json["nodes"];
  const int node_count = static_cast<int> (nodes.size ());
  std::vector<Eigen::Vector3d> translation (node_count, Eigen::Vector3d::Zero ());
  std::vector<Eigen::Quaterniond> rotation (node_count, Eigen::Quaterniond::Identity ());
  std::vector<int> parent (node_count, -1);
  for (int n = 0; n < node_count; ++n)
  {
    if (nodes[n].contains ("translation"))
      for (int c = 0; c < 3; ++c)
        translation[n][c] = nodes[n]["translation"][c];
    if (nodes[n].contains ("children"))
      for (const int child : nodes[n]["children"])
        parent[child] = n;
  }
  const nlohmann::json& animation = gltf.json["animations"][0];
  for (const nlohmann::json& channel : animation["channels"])
  {
    const nlohmann::json& sampler = animation["samplers"][channel["sampler"].get<int> ()];
    const std::vector<double> out = gltf.read (sampler["output"]);
    const int node = channel["target"]["node"];
    if (channel["target"]["path"] == "translation")
      translation[node] = Eigen::Vector3d (out[3 * f], out[3 * f + 1], out[3 * f + 2]);
    else
      rotation[node] = Eigen::Quaterniond (out[4 * f + 3], out[4 * f], out[4 * f + 1], out[4 * f + 2]).normalized ();
  }
  std::vector<Eigen::Affine3d> world (node_count);
  for (int n = 0; n < node_count; ++n)  // parents come first
  {
    const Eigen::Affine3d local = Eigen::Translation3d (translation[n]) * rotation[n];
    world[n] = parent[n] >= 0 ? world[parent[n]] * local : local;
  }
  const nlohmann::json& skin = gltf.json["skins"][0];
  const std::vector<double> inverse_bind = gltf.read (skin["inverseBindMatrices"]);
  const nlohmann::json& attributes = gltf.json["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<double> positions = gltf.read (attributes["POSITION"]);
  const std::vector<double> joints = gltf.read (attributes["JOINTS_0"]);
  const std::vector<double> weights = gltf.read (attributes["WEIGHTS_0"]);
  std::vector<Eigen::Affine3d> skinning;
  for (std::size_t j = 0; j < skin["joints"].size (); ++j)
  {
    Eigen::Matrix4d m;
    for (int k = 0; k < 16; ++k)
      m (k % 4, k / 4) = inverse_bind[16 * j + k];
    skinning.push_back (world[skin["joints"][j].get<int> ()] * Eigen::Affine3d (m));
  }
  std::vector<Eigen::Vector3d> posed;
  for (std::size_t v = 0; v < positions.size () / 3; ++v)
  {
    const Eigen::Vector3d p (positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    Eigen::Vector3d q = Eigen::Vector3d::Zero ();
    for (int k = 0; k < 4; ++k)
      q += weights[4 * v + k] * (skinning[static_cast<std::size_t> (joints[4 * v + k])] * p);
    posed.push_back (q);
  }
  return posed;
}

double
median (std::vector<double> values)
{
  std::nth_element (values.begin (), values.begin () + values.size () / 2, values.end ());
  return values[values.size () / 2];
}

TEST (GltfExport, TheSkinnedSurfaceFollowsTheBodyThroughTheFrames)
{
  // A generated human of one connectivity, so that vertex v of every frame is the same point
  // of the body: the rig, skinned to frame 0, must carry each vertex to where the body took it.
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset ("human");
  generator.setFrameCount (10);
  generator.setSeed (441);
  generator.setResolution (60);
  generator.setFixedConnectivity (true);
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  const Skeleton& skeleton = sequence.ground_truth;
  ASSERT_EQ (io::rigRestFrame (skeleton), 0);
  const TriangleMesh& rest = sequence.frames[0];
  const DecodedGltf gltf = decode (io::formatGltf (skeleton, rest, {0.04}));

  EXPECT_EQ (gltf.json["asset"]["version"], "2.0");
  const nlohmann::json& attributes = gltf.json["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<double> weights = gltf.read (attributes["WEIGHTS_0"]);
  ASSERT_EQ (weights.size (), 4u * static_cast<std::size_t> (rest.vertexCount ()));
  for (std::size_t v = 0; v < weights.size () / 4; ++v)
    EXPECT_NEAR (weights[4 * v] + weights[4 * v + 1] + weights[4 * v + 2] + weights[4 * v + 3], 1.0, 1e-6);
  const std::vector<double> times = gltf.read (gltf.json["animations"][0]["samplers"][0]["input"]);
  ASSERT_EQ (times.size (), 10u);
  EXPECT_NEAR (times.back (), 0.36, 1e-6);

  const double s = *skeleton.bbox_diagonal;
  for (const int f : {0, 4, 9})
  {
    const std::vector<Eigen::Vector3d> posed = posedSurface (gltf, f);
    std::vector<double> skinned_error, unmoved;
    for (int v = 0; v < rest.vertexCount (); ++v)
    {
      skinned_error.push_back ((posed[v] - sequence.frames[f].vertex (v)).norm () / s);
      unmoved.push_back ((rest.vertex (v) - sequence.frames[f].vertex (v)).norm () / s);
    }
    if (f == 0)
    {
      EXPECT_LT (*std::max_element (skinned_error.begin (), skinned_error.end ()), 1e-5) << "the rest pose";
      continue;
    }
    std::cout << "[ figures  ] frame " << f << ": skinned vertices " << 100.0 * median (skinned_error)
              << "% of the diagonal from the body (median), unmoved ones " << 100.0 * median (unmoved) << "%\n";
    // Distance-based weights blend differently from the generator's skinning near the joints:
    // the median vertex must follow the body closely, and far better than standing still.
    EXPECT_LT (median (skinned_error), 0.005) << "frame " << f;
    EXPECT_LT (median (skinned_error), 0.2 * median (unmoved)) << "frame " << f;
  }
}

TEST (GltfExport, RejectsWhatItCannotWrite)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset ("snake");
  generator.setFrameCount (3);
  generator.setResolution (60);
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  const Skeleton& skeleton = sequence.ground_truth;
  const TriangleMesh& rest = sequence.frames[0];
  EXPECT_NO_THROW (io::formatGltf (skeleton, rest));
  EXPECT_THROW (io::formatGltf (skeleton, rest, {0.0}), KinematicsException);
  EXPECT_THROW (io::formatGltf (skeleton, rest, {0.04, 5}), KinematicsException);
  EXPECT_THROW (io::formatGltf (skeleton, TriangleMesh ()), KinematicsException);
  Skeleton unknown = skeleton;
  for (auto& frame : unknown.positions)
    frame[1].reset ();
  EXPECT_THROW (io::formatGltf (unknown, rest), KinematicsException);
  EXPECT_THROW (io::writeGltf ("/nonexistent-folder/rig.gltf", skeleton, rest), KinematicsException);
}

TEST (GltfExport, ASkeletonOfOneJointCarriesTheWholeSurface)
{
  Skeleton one;
  one.joints = {{0, "only", -1}};
  for (int f = 0; f < 3; ++f)
    one.positions.push_back ({Eigen::Vector3d (0.1 * f, 0.0, 0.0)});
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset ("snake");
  generator.setFrameCount (1);
  generator.setResolution (60);
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  const TriangleMesh& surface = sequence.frames[0];
  const DecodedGltf gltf = decode (io::formatGltf (one, surface));
  const std::vector<Eigen::Vector3d> posed = posedSurface (gltf, 2);
  for (int v = 0; v < surface.vertexCount (); ++v)
    EXPECT_LT ((posed[v] - surface.vertex (v) - Eigen::Vector3d (0.2, 0.0, 0.0)).norm (), 1e-5) << "vertex " << v;
}

}  // namespace
}  // namespace kinematics
}  // namespace pcl
