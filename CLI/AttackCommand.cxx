#include "CommandSupport.h"
#include "Commands.h"

#include "vtkMeshAttack.h"

#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace swmcli
{

namespace
{

/// One attack of a chain: its type and the parameters given after it.
struct Stage
{
  std::string type;
  std::map<std::string, std::string> parameters;
};

struct TypeInfo
{
  const char* name;
  int attackType;
  const char* description;
  std::vector<std::pair<const char*, const char*>> parameters; // option, meaning (default)
};

const std::vector<TypeInfo>& attackTypes()
{
  static const std::vector<TypeInfo> types = {
    { "noise", vtkMeshAttack::NOISE, "random noise on every coordinate",
      { { "--amplitude", "relative to the mean distance to the centroid (0.001)" },
        { "--distribution", "uniform or gaussian (uniform)" }, { "--seed", "random seed (1)" } } },
    { "smooth", vtkMeshAttack::SMOOTHING, "Laplacian (umbrella) smoothing",
      { { "--iterations", "steps (10)" }, { "--lambda", "relaxation factor (0.03)" } } },
    { "quantize", vtkMeshAttack::QUANTIZATION, "coordinate quantisation",
      { { "--bits", "bits per coordinate (10)" } } },
    { "similarity", vtkMeshAttack::SIMILARITY, "random rotation, uniform scale and translation",
      { { "--min-scale", "(0.5)" }, { "--max-scale", "(2)" },
        { "--translation", "largest shift per axis, in bounding-box diagonals (0.5)" },
        { "--seed", "random seed (1)" } } },
    { "simplify", vtkMeshAttack::SIMPLIFICATION, "quadric decimation",
      { { "--ratio", "share of the faces removed (0.5)" } } },
    { "subdivide", vtkMeshAttack::SUBDIVISION, "one subdivision step",
      { { "--scheme", "midpoint, loop or butterfly (loop)" } } },
    { "crop", vtkMeshAttack::CROP, "a plane cut from a random direction",
      { { "--fraction", "share of the area removed (0.3)" }, { "--seed", "random seed (1)" } } },
    { "sinc", vtkMeshAttack::WINDOWED_SINC_SMOOTHING, "windowed-sinc smoothing",
      { { "--iterations", "steps (20)" },
        { "--passband", "pass band between 0 and 2; lower smooths more (0.1)" } } },
    { "remesh", vtkMeshAttack::IMPLICIT_REMESHING,
      "re-extract the surface from its signed distance sampled on a grid",
      { { "--vertex-ratio", "output vertices per input vertex (1)" } } },
  };
  return types;
}

std::string typesHelp()
{
  std::ostringstream text;
  text << "Attack types, in the order given (repeat --type for a chain; a type's parameters "
          "follow it):\n";
  for (const TypeInfo& type : attackTypes())
  {
    text << "  --type " << type.name << ": " << type.description << "\n";
    for (const auto& [option, meaning] : type.parameters)
    {
      text << "      " << option << " " << meaning << "\n";
    }
  }
  return text.str();
}

const TypeInfo& typeNamed(const std::string& name)
{
  for (const TypeInfo& type : attackTypes())
  {
    if (name == type.name)
    {
      return type;
    }
  }
  throw CommandError("unknown attack type '" + name + "'; run attack --help for the list");
}

double number(const Stage& stage, const char* option, double fallback)
{
  const auto it = stage.parameters.find(option);
  if (it == stage.parameters.end())
  {
    return fallback;
  }
  try
  {
    size_t used = 0;
    const double value = std::stod(it->second, &used);
    if (used != it->second.size())
    {
      throw std::invalid_argument("trailing characters");
    }
    return value;
  }
  catch (const std::exception&)
  {
    throw CommandError(
      std::string(option) + " of " + stage.type + " wants a number, not '" + it->second + "'");
  }
}

std::string word(const Stage& stage, const char* option, const char* fallback)
{
  const auto it = stage.parameters.find(option);
  return it == stage.parameters.end() ? fallback : it->second;
}

void configure(vtkMeshAttack* filter, const Stage& stage)
{
  const TypeInfo& type = typeNamed(stage.type);
  for (const auto& [option, value] : stage.parameters)
  {
    bool known = false;
    for (const auto& parameter : type.parameters)
    {
      known = known || option == parameter.first;
    }
    if (!known)
    {
      throw CommandError(option + " is not a parameter of --type " + stage.type);
    }
  }
  filter->SetAttackType(type.attackType);
  filter->SetSeed(static_cast<int>(number(stage, "--seed", 1)));
  filter->SetAmplitude(number(stage, "--amplitude", 0.001));
  const std::string distribution = word(stage, "--distribution", "uniform");
  if (distribution != "uniform" && distribution != "gaussian")
  {
    throw CommandError("--distribution is uniform or gaussian, not " + distribution);
  }
  filter->SetNoiseDistribution(
    distribution == "gaussian" ? vtkMeshAttack::GAUSSIAN : vtkMeshAttack::UNIFORM);
  filter->SetIterations(static_cast<int>(
    number(stage, "--iterations", type.attackType == vtkMeshAttack::SMOOTHING ? 10 : 20)));
  filter->SetPassBand(number(stage, "--passband", 0.1));
  filter->SetRemeshVertexRatio(number(stage, "--vertex-ratio", 1.0));
  filter->SetLambda(number(stage, "--lambda", 0.03));
  filter->SetQuantizationBits(static_cast<int>(number(stage, "--bits", 10)));
  filter->SetMinimumScale(number(stage, "--min-scale", 0.5));
  filter->SetMaximumScale(number(stage, "--max-scale", 2.0));
  filter->SetTranslationFraction(number(stage, "--translation", 0.5));
  filter->SetTargetReduction(number(stage, "--ratio", 0.5));
  filter->SetCropFraction(number(stage, "--fraction", 0.3));
  const std::string scheme = word(stage, "--scheme", "loop");
  if (scheme != "midpoint" && scheme != "loop" && scheme != "butterfly")
  {
    throw CommandError("--scheme is midpoint, loop or butterfly, not " + scheme);
  }
  filter->SetSubdivisionScheme(scheme == "midpoint" ? vtkMeshAttack::LINEAR
      : scheme == "loop"                            ? vtkMeshAttack::LOOP
                                                    : vtkMeshAttack::BUTTERFLY);
}

struct AttackOptions
{
  std::string input;
  std::string output;
  bool force = false;
};

void runAttack(const AttackOptions& options, const std::vector<std::string>& tokens)
{
  // The rest of the command line, in order: --type starts a stage, other options belong to it.
  std::vector<Stage> stages;
  for (size_t i = 0; i < tokens.size(); ++i)
  {
    const std::string& token = tokens[i];
    if (token.rfind("--", 0) != 0)
    {
      throw CommandError("unexpected argument '" + token + "'");
    }
    std::string name = token;
    std::string value;
    const size_t equals = token.find('=');
    if (equals != std::string::npos)
    {
      name = token.substr(0, equals);
      value = token.substr(equals + 1);
    }
    else if (i + 1 < tokens.size())
    {
      value = tokens[++i];
    }
    else
    {
      throw CommandError(name + " needs a value");
    }
    if (name == "--type")
    {
      typeNamed(value);
      stages.push_back({ value, {} });
    }
    else if (stages.empty())
    {
      throw CommandError(name + " comes before any --type");
    }
    else
    {
      stages.back().parameters[name] = value;
    }
  }
  if (stages.empty())
  {
    throw CommandError("give at least one --type; run attack --help for the list");
  }
  checkWritable(options.output, options.force, { options.input });
  vtkSmartPointer<vtkPolyData> mesh = readMesh(options.input);
  std::printf("read %s: %lld vertices, %lld polygons\n", options.input.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()));
  for (const Stage& stage : stages)
  {
    auto filter = vtkSmartPointer<vtkMeshAttack>::New();
    configure(filter, stage);
    filter->SetInputData(mesh);
    update(filter);
    mesh = filter->GetOutput();
    std::printf("%-10s -> %lld vertices, %lld polygons\n", stage.type.c_str(),
      static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(mesh->GetNumberOfPolys()));
  }
  writeMesh(mesh, options.output, options.force, { options.input });
  std::printf("wrote %s\n", options.output.c_str());
}

} // namespace

void addAttackCommand(CLI::App& app)
{
  auto options = std::make_shared<AttackOptions>();
  CLI::App* command = app.add_subcommand(
    "attack", "Apply seeded, deterministic attacks (a chain of --type options) to a mesh");
  command->footer(typesHelp());
  command->add_option("INPUT", options->input, "Mesh to attack")
    ->required()
    ->check(CLI::ExistingFile);
  command->add_option("OUTPUT", options->output, "Attacked mesh to write")->required();
  command->add_flag("--force", options->force, "Replace OUTPUT if it exists");
  command->allow_extras();
  command->callback([options, command]() { runAttack(*options, command->remaining()); });
}

} // namespace swmcli
