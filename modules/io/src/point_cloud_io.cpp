// PCD files in and out (a PCL adapter: includes PCL's io).

#include <pcl/kinematics/io/pcl_conversions.h>
#include <pcl/kinematics/io/point_cloud_io.h>
#include <pcl/kinematics/io/point_cloud_mesher.h>

#include "mesh_formats.h"

#include <pcl/kinematics/common/exceptions.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

const pcl::PCLPointField*
findField (const pcl::PCLPointCloud2& blob, const std::string& name)
{
  for (const pcl::PCLPointField& field : blob.fields)
    if (field.name == name)
      return &field;
  return nullptr;
}

/** Field \a field of point \a i, read here rather than by pcl::fromPCLPointCloud2, which warns
  * on stderr about every field of the point type that the file lacks. */
float
fieldValue (const pcl::PCLPointCloud2& blob, const pcl::PCLPointField& field, std::size_t i)
{
  const std::uint8_t* at = blob.data.data () + i * blob.point_step + field.offset;
  switch (field.datatype)
  {
  case pcl::PCLPointField::FLOAT32:
  {
    float value;
    std::memcpy (&value, at, sizeof (value));
    return value;
  }
  case pcl::PCLPointField::FLOAT64:
  {
    double value;
    std::memcpy (&value, at, sizeof (value));
    return static_cast<float> (value);
  }
  default:
    throw KinematicsException ("field '" + field.name + "' is not a floating-point number (PCD type " +
                               std::to_string (static_cast<int> (field.datatype)) + ")");
  }
}

/** Checks the header of a PCD file before PCL reads it: PCL 1.13's reader crashes on some
  * malformed headers instead of failing. Throws (without the file name) what is wrong. */
void
checkPcdHeader (std::string_view data)
{
  static const std::set<std::string> kHeaderKeys{"VERSION", "FIELDS", "SIZE",      "TYPE",  "COUNT",
                                                 "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS"};
  std::map<std::string, std::vector<std::string>> entries;
  std::size_t at = 0;
  std::string data_kind;
  while (at < data.size () && data_kind.empty ())
  {
    const std::size_t end = std::min (data.find ('\n', at), data.size ());
    std::istringstream line (std::string (data.substr (at, end - at)));
    at = end + 1;
    std::string key;
    if (!(line >> key) || key[0] == '#')
      continue;
    std::vector<std::string> values;
    for (std::string value; line >> value;)
      values.push_back (value);
    if (key == "DATA")
    {
      if (values.size () != 1 || (values[0] != "ascii" && values[0] != "binary" && values[0] != "binary_compressed"))
        throw KinematicsException ("the DATA line must say ascii, binary or binary_compressed");
      data_kind = values[0];
    }
    else if (!kHeaderKeys.count (key))
      throw KinematicsException ("not a PCD file: unknown header line '" + key + "'");
    entries[key] = values;
  }
  if (data_kind.empty ())
    throw KinematicsException ("not a PCD file: no DATA line");
  for (const char* key : {"FIELDS", "SIZE", "TYPE", "WIDTH", "POINTS"})
    if (entries[key].empty ())
      throw KinematicsException (std::string ("the PCD header has no ") + key + " line");
  const std::size_t fields = entries["FIELDS"].size ();
  if (entries["SIZE"].size () != fields || entries["TYPE"].size () != fields ||
      (!entries["COUNT"].empty () && entries["COUNT"].size () != fields))
    throw KinematicsException ("the PCD header's FIELDS, SIZE, TYPE and COUNT lines have different lengths");
  const auto number = [] (const std::string& text, const std::string& what) {
    std::size_t used = 0;
    unsigned long value = 0;
    try
    {
      value = std::stoul (text, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used != text.size () || text[0] == '-')
      throw KinematicsException ("the PCD header's " + what + " '" + text + "' is not a whole number");
    return value;
  };
  std::size_t point_bytes = 0;
  for (std::size_t f = 0; f < fields; ++f)
  {
    const unsigned long size = number (entries["SIZE"][f], "SIZE");
    const unsigned long count = entries["COUNT"].empty () ? 1 : number (entries["COUNT"][f], "COUNT");
    if (size != 1 && size != 2 && size != 4 && size != 8)
      throw KinematicsException ("the PCD header's SIZE of field '" + entries["FIELDS"][f] + "' is " + entries["SIZE"][f]);
    point_bytes += size * count;
  }
  const unsigned long width = number (entries["WIDTH"][0], "WIDTH");
  const unsigned long height = entries["HEIGHT"].empty () ? 1 : number (entries["HEIGHT"][0], "HEIGHT");
  const unsigned long points = number (entries["POINTS"][0], "POINTS");
  if (width * height != points)
    throw KinematicsException ("the PCD header says WIDTH x HEIGHT = " + std::to_string (width * height) + " but POINTS " +
                               std::to_string (points));
  if (points == 0)
    throw KinematicsException ("the point cloud has no points");
  if (data_kind == "binary" && data.size () - std::min (at, data.size ()) < points * point_bytes)
    throw KinematicsException ("the file is truncated: " + std::to_string (points) + " points need " +
                               std::to_string (points * point_bytes) + " bytes of data, it has " +
                               std::to_string (data.size () - std::min (at, data.size ())));
}

}  // namespace

bool
isPointCloudFile (const std::string& path)
{
  return detail::lowerExtension (path) == "pcd";
}

pcl::PointCloud<pcl::PointNormal>::Ptr
loadPointCloud (const std::string& path, bool& has_normals)
{
  try
  {
    detail::FileBuffer buffer;
    checkPcdHeader (buffer.read (path));
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (path);
  }
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  // PCL's reader also prints its reason to stderr; the exception carries ours.
  if (reader.read (path, blob) < 0)
    throw KinematicsException ("cannot read the point cloud: not a valid PCD file, or truncated", path);
  const pcl::PCLPointField* position[3] = {findField (blob, "x"), findField (blob, "y"), findField (blob, "z")};
  const pcl::PCLPointField* normal[3] = {findField (blob, "normal_x"), findField (blob, "normal_y"),
                                         findField (blob, "normal_z")};
  if (!position[0] || !position[1] || !position[2])
    throw KinematicsException ("the point cloud has no x, y, z fields", path);
  const std::size_t count = static_cast<std::size_t> (blob.width) * blob.height;
  if (count == 0)
    throw KinematicsException ("the point cloud has no points", path);
  has_normals = normal[0] && normal[1] && normal[2];
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>> ();
  cloud->resize (count);
  try
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      pcl::PointNormal& point = (*cloud)[i];
      point.x = fieldValue (blob, *position[0], i);
      point.y = fieldValue (blob, *position[1], i);
      point.z = fieldValue (blob, *position[2], i);
      point.normal_x = has_normals ? fieldValue (blob, *normal[0], i) : 0.0f;
      point.normal_y = has_normals ? fieldValue (blob, *normal[1], i) : 0.0f;
      point.normal_z = has_normals ? fieldValue (blob, *normal[2], i) : 0.0f;
    }
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (path);
  }
  cloud->is_dense = false;  // PCL's convention: NaN points mark missing measurements
  return cloud;
}

void
savePointCloud (const std::string& path, const Vertices& points, const Vertices& normals)
{
  const bool with_normals = normals.rows () > 0;
  if (with_normals && normals.rows () != points.rows ())
    throw KinematicsException ("savePointCloud: " + std::to_string (points.rows ()) + " points but " +
                                   std::to_string (normals.rows ()) + " normals",
                               path);
  const int fields = with_normals ? 6 : 3;
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
         << (with_normals ? "FIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
                            "COUNT 1 1 1 1 1 1\n"
                          : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
         << "WIDTH " << points.rows () << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.rows ()
         << "\nDATA binary\n";
  std::string content = header.str ();
  const std::size_t start = content.size ();
  content.resize (start + static_cast<std::size_t> (points.rows ()) * fields * sizeof (float));
  char* out = content.data () + start;
  // PCD's binary data is the host's float layout, which PCL reads the same way.
  for (Eigen::Index i = 0; i < points.rows (); ++i)
    for (int c = 0; c < fields; ++c)
    {
      const float value = static_cast<float> (c < 3 ? points (i, c) : normals (i, c - 3));
      std::memcpy (out, &value, sizeof (float));
      out += sizeof (float);
    }
  detail::writeFileAtomic (path, content);
}

TriangleMesh
meshPointSet (const Vertices& points, const PointCloudMesher& mesher)
{
  PointCloudMesher point_mesher = mesher;
  point_mesher.setInputCloud (toPointCloud (points));
  TriangleMesh mesh;
  point_mesher.reconstruct (mesh);
  return mesh;
}

TriangleMesh
loadMeshedPointCloud (const std::string& path, const PointCloudMesher& mesher)
{
  bool has_normals = false;
  PointCloudMesher frame_mesher = mesher;
  // Without normal fields the normals read as 0, and the mesher estimates them.
  frame_mesher.setInputCloud (pcl::PointCloud<pcl::PointNormal>::ConstPtr (loadPointCloud (path, has_normals)));
  TriangleMesh mesh;
  try
  {
    frame_mesher.reconstruct (mesh);
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (path);
  }
  return mesh;
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
