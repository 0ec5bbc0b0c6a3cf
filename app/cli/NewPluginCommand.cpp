// weft new-plugin NAME --kind force|integrator|collider|constraint [DIR]: writes DIR/NAME, a
// plugin project that builds against an installed Weft, with one working component of that
// kind and a QtTest test of it. It never writes into a folder that holds anything already.

#include "Arguments.h"
#include "Commands.h"
#include "ExitCodes.h"
#include "PluginLoading.h"
#include "PluginTemplates.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string_view>

namespace fs = std::filesystem;

namespace weft::cli {

namespace {

constexpr std::size_t kMaxNameLength = 64;

// Words the name cannot be: C and C++ keywords and alternative tokens (the name becomes a
// C++ identifier), and the targets CMake reserves (it becomes a target name).
constexpr std::array<std::string_view, 106> kReservedNames = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
    "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
    "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
    "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
    "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
    "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr",
    "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
    "requires", "restrict", "return", "short", "signed", "sizeof", "static", "static_assert",
    "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true", "try",
    "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
    "wchar_t", "while", "xor", "xor_eq",
    // CMake's reserved target names
    "all", "clean", "depend", "edit_cache", "help", "install", "list_install_components", "package",
    "package_source", "preinstall", "rebuild_cache", "test", "weft"};

// Why `name` cannot name a plugin, or nothing.
std::optional<std::string> nameProblem(const std::string& name) {
    const std::string rule = "a plugin name is a lower-case C identifier (a-z, 0-9 and _, "
                             "starting with a letter, at most " +
                             std::to_string(kMaxNameLength) + " characters), e.g. my_force";
    if (name.empty()) return "the name is empty; " + rule;
    const bool valid = name[0] >= 'a' && name[0] <= 'z' && name.size() <= kMaxNameLength &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                           return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                       });
    if (!valid) return "'" + name + "' is not a valid plugin name: " + rule;
    if (std::find(kReservedNames.begin(), kReservedNames.end(), name) != kReservedNames.end())
        return "'" + name + "' is reserved (a C++ keyword or a CMake target name); " + rule;
    return std::nullopt;
}

std::optional<ComponentKind> parseKind(const std::string& text) {
    for (ComponentKind kind : {ComponentKind::Force, ComponentKind::Integrator,
                               ComponentKind::Collider, ComponentKind::Constraint})
        if (text == componentKindName(kind)) return kind;
    return std::nullopt;
}

// The prefix this weft runs from (bin/weft -> the folder above bin), for the next steps.
fs::path ownPrefix() {
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::path() : exe.parent_path().parent_path();
}

std::string quoted(const fs::path& path) {
    const std::string text = path.string();
    return text.find_first_of(" '\"$\\") == std::string::npos ? text : "'" + text + "'";
}

}  // namespace

int newPluginCommand(const std::vector<std::string>& rawArgs) {
    std::optional<Arguments> parsed;
    std::string name;
    ComponentKind kind = ComponentKind::Force;
    fs::path target;
    try {
        parsed.emplace(rawArgs, std::set<std::string>{"--kind", "--plugin-dir"},
                       std::set<std::string>{});
        const auto& positionals = parsed->positionals();
        if (positionals.empty() || positionals.size() > 2)
            throw UsageError(
                "usage: weft new-plugin NAME --kind force|integrator|collider|constraint "
                "[DIR]");
        name = positionals[0];
        if (const auto problem = nameProblem(name)) throw UsageError(*problem);
        const auto kindText = parsed->value("--kind");
        if (!kindText)
            throw UsageError("--kind is required: force, integrator, collider or constraint");
        const auto parsedKind = parseKind(*kindText);
        if (!parsedKind)
            throw UsageError("unknown kind '" + *kindText +
                             "'; expected force, integrator, collider or constraint");
        kind = *parsedKind;
        target = fs::path(positionals.size() == 2 ? positionals[1] : ".") / name;
    } catch (const UsageError& e) {
        std::cerr << "weft new-plugin: " << e.what() << "\n";
        return kExitBadInput;
    }

    // A type that a loaded plugin provides already would be refused next to it at load time.
    const auto registry = loadRegistry(parsed->values("--plugin-dir"), true);
    if (registry->find(name)) {
        std::cerr << "weft new-plugin: '" << name << "' is already a component type, from "
                  << registry->originOf(name)
                  << "; a plugin declaring it again would be refused as "
                  << "a duplicate type: choose another name\n";
        return kExitBadInput;
    }

    std::error_code error;
    if (fs::exists(target, error)) {
        if (!fs::is_directory(target, error)) {
            std::cerr << "weft new-plugin: " << target.string() << " exists and is not a folder; "
                      << "nothing was written\n";
            return kExitBadInput;
        }
        if (!fs::is_empty(target, error) || error) {
            std::cerr << "weft new-plugin: " << target.string()
                      << " already exists and is not empty; "
                      << "nothing was written (choose another NAME or DIR)\n";
            return kExitBadInput;
        }
    }

    const std::vector<TemplateFile> files = pluginTemplate(name, kind);
    for (const TemplateFile& file : files) {
        const fs::path path = target / file.path;
        fs::create_directories(path.parent_path(), error);
        std::ofstream out;
        if (!error) out.open(path, std::ios::binary);
        out << file.text;
        out.close();
        if (error || !out) {
            std::cerr << "weft new-plugin: cannot write " << path.string() << ": "
                      << (error ? error.message() : std::string("write failed")) << "\n";
            return kExitBadInput;
        }
    }

    const fs::path build = target / "build";
    const fs::path prefix = ownPrefix();
    const bool installed =
        !prefix.empty() &&
        fs::exists(prefix / "lib" / "cmake" / "Weft" / "WeftConfig.cmake", error);
    std::cout << "weft new-plugin: wrote the " << componentKindName(kind) << " plugin '" << name
              << "' in " << target.string() << ":\n";
    for (const TemplateFile& file : files)
        std::cout << "  " << (target / file.path).string() << "\n";
    std::cout << "\nBuild it, run its test and list it:\n"
              << "  cmake -S " << quoted(target) << " -B " << quoted(build)
              << " -G Ninja -DCMAKE_PREFIX_PATH="
              << (installed ? quoted(prefix) : std::string("<the prefix Weft is installed in>"))
              << "\n"
              << "  cmake --build " << quoted(build) << " && ctest --test-dir " << quoted(build)
              << "\n"
              << "  weft plugins --plugin-dir " << quoted(build / "plugins") << "\n";
    if (!installed)
        std::cout
            << "(this weft runs from a build tree: install it first with cmake --install BUILD "
               "--prefix PREFIX)\n";
    return kExitSuccess;
}

}  // namespace weft::cli
