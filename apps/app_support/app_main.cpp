#include "app_main.h"

#include <pcl/kinematics/common/exceptions.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <unistd.h>

namespace pcl {
namespace kinematics {
namespace apps {

int
runApp (CLI::App& app, int argc, char** argv, const std::function<int ()>& body)
{
  app.set_version_flag ("--version", std::string (app.get_name ()) + " (pcl_kinematics) " + PCL_KINEMATICS_VERSION);
  try
  {
    app.parse (argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return app.exit (e);
  }
  catch (const CLI::CallForVersion& e)
  {
    return app.exit (e);
  }
  catch (const CLI::CallForAllHelp& e)
  {
    return app.exit (e);
  }
  catch (const CLI::ParseError& e)
  {
    std::fprintf (stderr, "%s: error: %s (see --help)\n", app.get_name ().c_str (), e.what ());
    return kExitBadInput;
  }
  try
  {
    return body ();
  }
  catch (const std::exception& e)
  {
    // On a terminal a progress bar may still be open on the current line.
    std::fprintf (stderr, "%s%s: error: %s\n", ::isatty (STDERR_FILENO) ? "\n" : "",
                  app.get_name ().c_str (), e.what ());
    return kExitBadInput;
  }
}

bool
parseNumber (const std::string& text, double& value)
{
  std::size_t used = 0;
  try
  {
    value = std::stod (text, &used);
  }
  catch (const std::exception&)
  {
    return false;
  }
  return used == text.size () && std::isfinite (value);
}

CLI::Validator
validatorFrom (const std::function<void (const std::string&)>& parse, const std::string& description)
{
  return CLI::Validator (
      [parse] (std::string& text) {
        try
        {
          parse (text);
          return std::string ();
        }
        catch (const std::exception& e)
        {
          return std::string (e.what ());
        }
      },
      description);
}

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
