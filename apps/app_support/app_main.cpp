#include "app_main.h"

#include <pcl/kinematics/common/exceptions.h>

#include <cstdio>
#include <exception>
#include <unistd.h>

namespace pcl {
namespace kinematics {
namespace apps {

int
runApp (CLI::App& app, int argc, char** argv, const std::function<int ()>& body)
{
  try
  {
    app.parse (argc, argv);
  }
  catch (const CLI::CallForHelp& e)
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

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
