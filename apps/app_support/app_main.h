#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace pcl {
namespace kinematics {
namespace apps {

/** \brief Exit code for bad input or bad options: the reason is one line on stderr. */
constexpr int kExitBadInput = 2;

/** \brief Parses the command line with \a app, then runs \a body, turning every error into one
  * line `<name>: error: <reason>` on stderr and exit code 2 (CLI11's --help exits 0).
  */
int
runApp (CLI::App& app, int argc, char** argv, const std::function<int ()>& body);

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
