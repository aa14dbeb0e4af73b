// raylab: the trusted command line of the course kit. It never links student code.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "raylab/image_error.h"

int main(int argc, char** argv) {
  using namespace raylab::cli;
  CLI::App app{
      "raylab: the course kit's trusted tool. It converts and compares images, renders and\n"
      "checks the reference images, and writes the students' handout; grading, checking and\n"
      "stability reports join it as the course grows.\n"
      "Run 'raylab COMMAND --help' for the details of a command."};
  app.name("raylab");
  app.set_version_flag("--version", std::string("raylab ") + RAYLAB_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  int exit_code = exit_ok;
  add_convert_command(app, exit_code);
  add_diff_command(app, exit_code);
  add_refs_command(app, exit_code);
  add_handout_command(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);  // --help: exit 0
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the problem and the usage to stderr
    return exit_error;
  } catch (const raylab::ImageFileError& e) {
    std::cerr << "raylab: " << e.what() << "\n";
    return exit_error;
  } catch (const std::exception& e) {
    std::cerr << "raylab: " << e.what() << "\n";
    return exit_error;
  }
  return exit_code;
}
