// facet's command line: subcommands over the library. Exit codes: 0 done, 1 bad input (a file,
// a value), 2 a usage error (an unknown option, a malformed flag).
#include <iostream>

#include <CLI/CLI.hpp>

#include <facet/facet.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include "scene_flags.hpp"

int main(int argc, char** argv) {
    CLI::App app{"facet: a fast CPU renderer for triangle meshes"};
    app.set_version_flag("--version", std::string("facet ") + facet::kVersion);
    app.require_subcommand(1);
    const facet::cli::Run render = facet::cli::addRenderCommand(app);
    const facet::cli::Run batch = facet::cli::addBatchCommand(app);
    const facet::cli::Run info = facet::cli::addInfoCommand(app);
    const facet::cli::Run materials = facet::cli::addMaterialsCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "facet: error: " << e.what() << " (see facet --help)\n";
        return 2;
    }
    try {
        if (app.got_subcommand("render")) return render();
        if (app.got_subcommand("batch")) return batch();
        if (app.got_subcommand("info")) return info();
        return materials();
    } catch (const facet::cli::UsageError& e) {
        std::cerr << "facet: error: " << e.what() << "\n";
        return 2;
    } catch (const facet::Error& e) {
        std::cerr << "facet: error: " << facet::cli::describe(e) << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << "facet: error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "facet: error: " << e.what() << "\n";
        return 1;
    }
}
