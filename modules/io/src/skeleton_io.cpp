// skeleton.json (../shared/spec/skeleton-json.md) read and written with nlohmann-json. The
// reader checks every field it knows, naming it in the error ("joints[2].parent"), ignores the
// fields it does not know, and then checks the tree with Skeleton::validate().

#include <pcl/kinematics/io/skeleton_io.h>

#include "mesh_formats.h"

#include <pcl/kinematics/common/exceptions.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kFormatName = "pcl_kinematics/skeleton";
constexpr int kFormatVersion = 1;

const char*
typeName (const Json& value)
{
  return value.is_null () ? "null" : value.type_name ();
}

/** Reads the fields of one document, naming \a origin and the field in every error. */
class FieldReader
{
public:
  explicit FieldReader (std::string origin) : origin_ (std::move (origin)) {}

  [[noreturn]] void
  fail (const std::string& field, const std::string& what) const
  {
    throw KinematicsException ("field '" + field + "': " + what, origin_);
  }

  const Json&
  required (const Json& object, const char* key, const std::string& prefix = {}) const
  {
    const auto it = object.find (key);
    if (it == object.end ())
      throw KinematicsException ("missing field '" + prefix + key + "'", origin_);
    return *it;
  }

  /** The member \a key of \a object, or nullptr when it is absent or null. */
  static const Json*
  optional (const Json& object, const char* key)
  {
    const auto it = object.find (key);
    return it == object.end () || it->is_null () ? nullptr : &*it;
  }

  int
  integer (const Json& value, const std::string& field) const
  {
    // 3.0 is accepted as 3: some writers print every number as a float.
    if (!value.is_number ())
      fail (field, std::string ("expected an integer, found ") + typeName (value));
    const double number = value.get<double> ();
    if (value.is_number_float () && number != std::floor (number))
      fail (field, "expected an integer, found " + value.dump ());
    if (number < std::numeric_limits<int>::min () || number > std::numeric_limits<int>::max ())
      fail (field, "the integer " + value.dump () + " is out of range");
    return value.is_number_integer () ? static_cast<int> (value.get<long long> ()) : static_cast<int> (number);
  }

  double
  number (const Json& value, const std::string& field) const
  {
    if (!value.is_number ())
      fail (field, std::string ("expected a number, found ") + typeName (value));
    return value.get<double> ();
  }

  std::string
  string (const Json& value, const std::string& field) const
  {
    if (!value.is_string ())
      fail (field, std::string ("expected a string, found ") + typeName (value));
    return value.get<std::string> ();
  }

  const Json&
  array (const Json& value, const std::string& field) const
  {
    if (!value.is_array ())
      fail (field, std::string ("expected an array, found ") + typeName (value));
    return value;
  }

  const Json&
  object (const Json& value, const std::string& field) const
  {
    if (!value.is_object ())
      fail (field, std::string ("expected an object, found ") + typeName (value));
    return value;
  }

  const std::string&
  origin () const { return origin_; }

private:
  std::string origin_;
};

std::string
indexed (const std::string& name, std::size_t i)
{
  return name + "[" + std::to_string (i) + "]";
}

void
readJoints (const FieldReader& reader, const Json& root, Skeleton& skeleton)
{
  const Json& joints = reader.array (reader.required (root, "joints"), "joints");
  for (std::size_t j = 0; j < joints.size (); ++j)
  {
    const std::string field = indexed ("joints", j);
    const Json& entry = reader.object (joints[j], field);
    SkeletonJoint joint;
    joint.id = reader.integer (reader.required (entry, "id", field + "."), field + ".id");
    joint.parent = reader.integer (reader.required (entry, "parent", field + "."), field + ".parent");
    if (const Json* name = FieldReader::optional (entry, "name"))
      joint.name = reader.string (*name, field + ".name");
    skeleton.joints.push_back (joint);
  }
}

void
readBones (const FieldReader& reader, const Json& root, Skeleton& skeleton)
{
  const Json& bones = reader.array (reader.required (root, "bones"), "bones");
  for (std::size_t b = 0; b < bones.size (); ++b)
  {
    const std::string field = indexed ("bones", b);
    const Json& entry = reader.object (bones[b], field);
    SkeletonBone bone;
    bone.parent = reader.integer (reader.required (entry, "parent", field + "."), field + ".parent");
    bone.child = reader.integer (reader.required (entry, "child", field + "."), field + ".child");
    bone.length = reader.number (reader.required (entry, "length", field + "."), field + ".length");
    skeleton.bones.push_back (bone);
  }
}

void
readPositions (const FieldReader& reader, const Json& root, int frame_count, Skeleton& skeleton)
{
  const Json& positions = reader.array (reader.required (root, "positions"), "positions");
  if (static_cast<long long> (positions.size ()) != frame_count)
    reader.fail ("positions", "has " + std::to_string (positions.size ()) +
                                  " frames but 'frame_count' is " + std::to_string (frame_count));
  const std::size_t joint_count = skeleton.joints.size ();
  skeleton.positions.resize (positions.size ());
  for (std::size_t f = 0; f < positions.size (); ++f)
  {
    const std::string field = indexed ("positions", f);
    const Json& frame = reader.array (positions[f], field);
    if (frame.size () != joint_count)
      reader.fail (field, "has " + std::to_string (frame.size ()) + " entries for " +
                              std::to_string (joint_count) + " joints");
    skeleton.positions[f].resize (joint_count);
    for (std::size_t j = 0; j < joint_count; ++j)
    {
      const Json& entry = frame[j];
      if (entry.is_null ())
        continue;  // unknown in this frame
      const std::string entry_field = field + "[" + std::to_string (j) + "]";
      if (!entry.is_array () || entry.size () != 3)
        reader.fail (entry_field, "expected null or [x, y, z], found " + entry.dump ().substr (0, 40));
      Eigen::Vector3d position;
      for (int c = 0; c < 3; ++c)
        position[c] = reader.number (entry[c], entry_field);
      skeleton.positions[f][j] = position;
    }
  }
}

/** An array of booleans, the JSON \a value of \a field. */
std::vector<bool>
readBooleans (const FieldReader& reader, const Json& value, const std::string& field)
{
  reader.array (value, field);
  std::vector<bool> booleans;
  for (std::size_t i = 0; i < value.size (); ++i)
  {
    if (!value[i].is_boolean ())
      reader.fail (indexed (field, i), std::string ("expected true or false, found ") + typeName (value[i]));
    booleans.push_back (value[i].get<bool> ());
  }
  return booleans;
}

/** The optional "inferred": one array of booleans per frame, one per joint. */
void
readInferred (const FieldReader& reader, const Json& root, Skeleton& skeleton)
{
  const Json* inferred = FieldReader::optional (root, "inferred");
  if (!inferred)
    return;
  reader.array (*inferred, "inferred");
  for (std::size_t f = 0; f < inferred->size (); ++f)
    skeleton.inferred.push_back (readBooleans (reader, (*inferred)[f], indexed ("inferred", f)));
}

void
readIntervals (const FieldReader& reader, const Json& root, Skeleton& skeleton)
{
  const Json* intervals = FieldReader::optional (root, "intervals");
  if (!intervals)
    return;
  reader.array (*intervals, "intervals");
  for (std::size_t i = 0; i < intervals->size (); ++i)
  {
    const std::string field = indexed ("intervals", i);
    const Json& entry = (*intervals)[i];
    if (!entry.is_array () || entry.size () != 2)
      reader.fail (field, "expected [begin, end], found " + entry.dump ().substr (0, 40));
    skeleton.intervals.push_back (Interval{reader.integer (entry[0], field), reader.integer (entry[1], field)});
  }
}

void
readGroundTruth (const FieldReader& reader, const Json& root, int frame_count, Skeleton& skeleton)
{
  if (const Json* changes = FieldReader::optional (root, "topology_changes"))
  {
    reader.array (*changes, "topology_changes");
    for (std::size_t i = 0; i < changes->size (); ++i)
    {
      const int frame = reader.integer ((*changes)[i], indexed ("topology_changes", i));
      if (frame < 0 || frame >= frame_count)
        reader.fail (indexed ("topology_changes", i), "frame " + std::to_string (frame) +
                                                          " is outside 0.." + std::to_string (frame_count - 1));
      skeleton.topology_changes.push_back (frame);
    }
  }
  if (const Json* articulated = FieldReader::optional (root, "articulated"))
    skeleton.articulated = readBooleans (reader, *articulated, "articulated");
  for (const char* key : {"height", "bbox_diagonal"})
    if (const Json* value = FieldReader::optional (root, key))
    {
      const double number = reader.number (*value, key);
      if (!(number > 0.0) || !std::isfinite (number))
        reader.fail (key, "must be a positive number, found " + value->dump ());
      (std::string (key) == "height" ? skeleton.height : skeleton.bbox_diagonal) = number;
    }
}

std::string
dumpCompact (const OrderedJson& value)
{
  // Invalid UTF-8 in a name is replaced rather than thrown on: the file stays readable.
  return value.dump (-1, ' ', false, OrderedJson::error_handler_t::replace);
}

/** `"key": [` one element per line `]`, or `"key": []`. */
std::string
arrayField (const char* key, const std::vector<std::string>& items)
{
  std::string out = "  \"" + std::string (key) + "\": [";
  if (items.empty ())
    return out + "]";
  for (std::size_t i = 0; i < items.size (); ++i)
    out += (i == 0 ? "\n    " : ",\n    ") + items[i];
  return out + "\n  ]";
}

}  // namespace

Skeleton
parseSkeleton (const std::string& text, const std::string& origin)
{
  Json root;
  try
  {
    root = Json::parse (text);
  }
  catch (const Json::parse_error& error)
  {
    // nlohmann's message starts with "[json.exception.parse_error.101] ": keep the useful part.
    std::string what = error.what ();
    const std::size_t bracket = what.find ("] ");
    if (what.rfind ("[json.exception", 0) == 0 && bracket != std::string::npos)
      what.erase (0, bracket + 2);
    throw KinematicsException ("invalid JSON: " + what, origin);
  }
  const FieldReader reader (origin);
  if (!root.is_object ())
    throw KinematicsException (std::string ("the document must be a JSON object, not ") + typeName (root),
                               origin);

  const std::string format = reader.string (reader.required (root, "format"), "format");
  if (format != kFormatName)
    reader.fail ("format", "is '" + format + "', expected '" + kFormatName + "'");
  const int version = reader.integer (reader.required (root, "version"), "version");
  if (version != kFormatVersion)
    reader.fail ("version", "is " + std::to_string (version) + "; this reader knows version " +
                                std::to_string (kFormatVersion));
  const int frame_count = reader.integer (reader.required (root, "frame_count"), "frame_count");
  if (frame_count < 0)
    reader.fail ("frame_count", "must not be negative");

  Skeleton skeleton;
  if (const Json* source = FieldReader::optional (root, "source"))
    skeleton.source = reader.string (*source, "source");
  readJoints (reader, root, skeleton);
  readBones (reader, root, skeleton);
  readPositions (reader, root, frame_count, skeleton);
  readInferred (reader, root, skeleton);
  readIntervals (reader, root, skeleton);
  readGroundTruth (reader, root, frame_count, skeleton);
  try
  {
    skeleton.validate ();
  }
  catch (const KinematicsException& error)
  {
    throw KinematicsException ("invalid skeleton: " + error.reason (), origin);
  }
  return skeleton;
}

Skeleton
readSkeleton (const std::string& path)
{
  std::string text;
  try
  {
    text = detail::readWholeFile (path);
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (path);
  }
  return parseSkeleton (text, path);
}

std::string
formatSkeleton (const Skeleton& skeleton)
{
  skeleton.validate ();  // also rejects NaN positions, which JSON would turn into null
  for (const auto& value : {skeleton.height, skeleton.bbox_diagonal})
    if (value && !std::isfinite (*value))
      throw KinematicsException ("the skeleton's height or bbox_diagonal is not finite");

  std::vector<std::string> joints;
  for (const SkeletonJoint& joint : skeleton.joints)
    joints.push_back (dumpCompact (OrderedJson{{"id", joint.id}, {"name", joint.name}, {"parent", joint.parent}}));
  std::vector<std::string> bones;
  for (const SkeletonBone& bone : skeleton.bones)
    bones.push_back (
        dumpCompact (OrderedJson{{"parent", bone.parent}, {"child", bone.child}, {"length", bone.length}}));
  std::vector<std::string> positions;
  for (const auto& frame : skeleton.positions)
  {
    OrderedJson row = OrderedJson::array ();
    for (const Skeleton::Position& position : frame)
      row.push_back (position ? OrderedJson{(*position)[0], (*position)[1], (*position)[2]} : OrderedJson ());
    positions.push_back (dumpCompact (row));
  }
  OrderedJson intervals = OrderedJson::array ();
  for (const Interval& interval : skeleton.intervals)
    intervals.push_back (OrderedJson{interval.begin, interval.end});

  std::vector<std::string> fields = {
      "  \"format\": " + dumpCompact (kFormatName),
      "  \"version\": " + std::to_string (kFormatVersion),
      "  \"source\": " + dumpCompact (skeleton.source),
      "  \"frame_count\": " + std::to_string (skeleton.frameCount ()),
      arrayField ("joints", joints),
      arrayField ("bones", bones),
      arrayField ("positions", positions),
      "  \"intervals\": " + dumpCompact (intervals)};
  if (!skeleton.inferred.empty ())
  {
    std::vector<std::string> inferred;
    for (const std::vector<bool>& frame : skeleton.inferred)
      inferred.push_back (dumpCompact (frame));
    fields.push_back (arrayField ("inferred", inferred));
  }
  // Ground-truth fields only where they are set.
  if (!skeleton.topology_changes.empty ())
    fields.push_back ("  \"topology_changes\": " + dumpCompact (skeleton.topology_changes));
  if (!skeleton.articulated.empty ())
    fields.push_back ("  \"articulated\": " + dumpCompact (skeleton.articulated));
  if (skeleton.height)
    fields.push_back ("  \"height\": " + dumpCompact (*skeleton.height));
  if (skeleton.bbox_diagonal)
    fields.push_back ("  \"bbox_diagonal\": " + dumpCompact (*skeleton.bbox_diagonal));

  std::string out = "{\n";
  for (std::size_t i = 0; i < fields.size (); ++i)
    out += fields[i] + (i + 1 < fields.size () ? ",\n" : "\n");
  return out + "}\n";
}

void
writeSkeleton (const std::string& path, const Skeleton& skeleton)
{
  std::string text;
  try
  {
    text = formatSkeleton (skeleton);
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (path);
  }
  detail::writeFileAtomic (path, text);
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
