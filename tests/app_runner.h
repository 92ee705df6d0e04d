#pragma once

// Runs a built command-line program of the project, as a user would, and captures what it
// printed and its exit code.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace pcl {
namespace kinematics {
namespace test {

/** \brief What a program run gave. */
struct AppOutcome
{
  int exit_code = -1;
  std::string out;
  std::string err;
};

/** \brief The built program \a name (in <build>/apps). */
inline std::filesystem::path
appPath (const std::string& name)
{
  return std::filesystem::path (PCL_KINEMATICS_APPS_DIR) / name;
}

/** \brief Runs program \a name with \a arguments (shell syntax), its output captured through
  * files in \a scratch.
  */
inline AppOutcome
runApp (const std::string& name, const std::string& arguments, const std::filesystem::path& scratch)
{
  const std::filesystem::path out = scratch / (name + ".stdout");
  const std::filesystem::path err = scratch / (name + ".stderr");
  const std::string command = "\"" + appPath (name).string () + "\" " + arguments + " > \"" +
                              out.string () + "\" 2> \"" + err.string () + "\"";
  const int status = std::system (command.c_str ());
  auto slurp = [] (const std::filesystem::path& path) {
    std::ifstream in (path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf ();
    return text.str ();
  };
  AppOutcome outcome;
  outcome.exit_code = WIFEXITED (status) ? WEXITSTATUS (status) : -1;
  outcome.out = slurp (out);
  outcome.err = slurp (err);
  std::filesystem::remove (out);
  std::filesystem::remove (err);
  return outcome;
}

}  // namespace test
}  // namespace kinematics
}  // namespace pcl
