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
  * line `<name>: error: <reason>` on stderr and exit code 2. Adds `--version`; it and CLI11's
  * --help print and exit 0.
  */
int
runApp (CLI::App& app, int argc, char** argv, const std::function<int ()>& body);

/** \brief \a text as one whole, finite number in \a value; false for anything else ("", "1.5x",
  * "nan", "inf").
  */
bool
parseNumber (const std::string& text, double& value);

/** \brief A CLI11 check that accepts what \a parse accepts and reports the message of what it
  * throws otherwise; \a description names the accepted form in --help (e.g. "NUMBER|auto").
  */
CLI::Validator
validatorFrom (const std::function<void (const std::string&)>& parse, const std::string& description);

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
