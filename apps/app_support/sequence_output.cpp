#include <sequence_output.h>

#include <cstdio>
#include <regex>
#include <vector>

namespace pcl {
namespace kinematics {
namespace apps {

std::string
sequenceFrameName (int f, const std::string& extension)
{
  char number[16];
  std::snprintf (number, sizeof (number), "%04d", f);
  return "frame_" + std::string (number) + "." + extension;
}

void
removeEarlierSequence (const std::filesystem::path& dir)
{
  std::filesystem::remove (dir / "ground_truth.json");
  const std::regex frame_file ("frame_[0-9]{4,}\\.(ply|pcd)");
  std::vector<std::filesystem::path> stale;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator (dir))
    if (entry.is_regular_file () && std::regex_match (entry.path ().filename ().string (), frame_file))
      stale.push_back (entry.path ());
  for (const std::filesystem::path& path : stale)
    std::filesystem::remove (path);
}

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
