// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CommandSupport.h"
#include "Commands.h"
#include "ProgressDisplay.h"

#include "swmAttackTable.h"
#include "vtkMeshAttack.h"

#include "swm/Types.h"

#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace swmcli
{

namespace
{

using swm::bridge::AttackStep;

/// Throws CommandError, with the attack table's reason, unless the table can set up the step.
void checkStage(const AttackStep& stage)
{
  try
  {
    swm::bridge::configuredAttack(stage);
  }
  catch (const swm::Error& e)
  {
    throw CommandError(std::string(e.what()) + "; run attack --help for the list");
  }
}

/// The rest of the command line, in order: --type starts a stage, other options belong to it.
std::vector<AttackStep> parseStages(const std::vector<std::string>& tokens)
{
  std::vector<AttackStep> stages;
  for (size_t i = 0; i < tokens.size(); ++i)
  {
    const std::string& token = tokens[i];
    if (token.rfind("--", 0) != 0)
    {
      throw CommandError("unexpected argument '" + token + "'");
    }
    std::string name = token.substr(2);
    std::string value;
    const size_t equals = name.find('=');
    if (equals != std::string::npos)
    {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
    }
    else if (i + 1 < tokens.size())
    {
      value = tokens[++i];
    }
    else
    {
      throw CommandError("--" + name + " needs a value");
    }
    if (name == "type")
    {
      stages.push_back({ value, {} });
      checkStage(stages.back()); // an unknown type fails before the work
    }
    else if (stages.empty())
    {
      throw CommandError("--" + name + " comes before any --type");
    }
    else
    {
      stages.back().parameters.emplace_back(name, value);
    }
  }
  if (stages.empty())
  {
    throw CommandError("give at least one --type; run attack --help for the list");
  }
  return stages;
}

struct AttackOptions
{
  std::string input;
  std::string output;
  bool force = false;
};

void runAttack(const AttackOptions& options, const std::vector<std::string>& tokens)
{
  const std::vector<AttackStep> stages = parseStages(tokens);
  for (const AttackStep& stage : stages)
  {
    checkStage(stage); // every parameter is checked before the work
  }
  checkWritable(options.output, options.force, { options.input });
  vtkSmartPointer<vtkPolyData> mesh = readMesh(options.input);
  std::printf("read %s: %lld vertices, %lld polygons\n", options.input.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()));
  swm::bridge::AttackChainRun run;
  run.update = update;
  run.ran = [](const AttackStep& stage, vtkPolyData* output)
  {
    std::printf("%-10s -> %lld vertices, %lld polygons\n", stage.attack.c_str(),
      static_cast<long long>(output->GetNumberOfPoints()),
      static_cast<long long>(output->GetNumberOfPolys()));
  };
  mesh = swm::bridge::applyAttacks(mesh, stages, run);
  writeMesh(mesh, options.output, options.force, { options.input });
  std::printf("wrote %s\n", options.output.c_str());
}

} // namespace

void addAttackCommand(CLI::App& app)
{
  auto options = std::make_shared<AttackOptions>();
  CLI::App* command = app.add_subcommand(
    "attack", "Apply seeded, deterministic attacks (a chain of --type options) to a mesh");
  command->footer("Attack types, in the order given (repeat --type for a chain; a type's "
                  "parameters follow it, with their defaults in parentheses):\n" +
    vtkMeshAttack::GetAttackTableHelp());
  command->add_option("INPUT", options->input, "Mesh to attack")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("OUTPUT", options->output, "Attacked mesh to write")->required();
  command->add_flag("--force", options->force, "Replace OUTPUT if it exists");
  command->allow_extras();
  // Its stages' options are its own to parse, so none may fall through to the program's; the
  // program's --quiet is taken out of them instead.
  command->fallthrough(false);
  command->callback(
    [options, command]()
    {
      std::vector<std::string> tokens;
      for (const std::string& token : command->remaining())
      {
        if (token == "--quiet" || token == "-q")
        {
          ProgressDisplay::setQuiet(true);
        }
        else
        {
          tokens.push_back(token);
        }
      }
      runAttack(*options, tokens);
    });
}

} // namespace swmcli
