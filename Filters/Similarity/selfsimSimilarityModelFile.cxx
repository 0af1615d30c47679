// SPDX-License-Identifier: GPL-3.0-or-later
// Saving and loading similarity models: versioned JSON, atomic writes, full validation.
#include "selfsimFiles.h"
#include "selfsimSimilarityModel.h"

#include "selfsimError.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace selfsim
{
namespace
{
using Json = nlohmann::json;

constexpr const char* FormatName = "selfsim-similarity-model";

std::string Hex(std::uint64_t value)
{
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(value));
  return text;
}

Json FacesWith(const std::vector<int>& faceLabels, int label)
{
  Json faces = Json::array();
  for (size_t f = 0; f < faceLabels.size(); ++f)
  {
    if (faceLabels[f] == label)
    {
      faces.push_back(f);
    }
  }
  return faces;
}

/// Reads a finite number, or throws with the field's name.
double Number(const Json& value, const std::string& what)
{
  if (!value.is_number())
  {
    throw Error(what + " is not a number");
  }
  const double x = value.get<double>();
  if (!std::isfinite(x))
  {
    throw Error(what + " is not finite");
  }
  return x;
}

int Index(const Json& value, int size, const std::string& what)
{
  if (!value.is_number_integer())
  {
    throw Error(what + " is not an integer");
  }
  const long long i = value.get<long long>();
  if (i < 0 || i >= size)
  {
    throw Error(
      what + " = " + std::to_string(i) + " is out of range [0, " + std::to_string(size) + ")");
  }
  return static_cast<int>(i);
}

const Json& Field(const Json& object, const char* name, const std::string& where)
{
  if (!object.is_object() || !object.contains(name))
  {
    throw Error(where + " has no \"" + name + "\"");
  }
  return object.at(name);
}

std::vector<int> Indices(const Json& list, int size, const std::string& what)
{
  if (!list.is_array())
  {
    throw Error(what + " is not a list");
  }
  std::vector<int> out;
  out.reserve(list.size());
  for (size_t i = 0; i < list.size(); ++i)
  {
    out.push_back(Index(list[i], size, what + "[" + std::to_string(i) + "]"));
  }
  return out;
}
} // namespace

void SimilarityModel::Save(const std::string& path, const std::vector<int>& faceLabels) const
{
  if (!this->HasSignature())
  {
    throw Error("no signature: nothing to save");
  }
  const MultiScaleSignature& S = this->Perturbed;
  Json model;
  model["format"] = FormatName;
  model["version"] = FormatVersion;
  Json signature;
  signature["name"] = S.Name();
  signature["kind"] = ScaleKindName(S.Kind());
  signature["scales"] =
    std::vector<double>(S.Scales().data(), S.Scales().data() + S.Scales().size());
  signature["vertices"] = S.NumberOfVertices();
  signature["checksum"] = Hex(S.Checksum());
  signature["unit"] = S.Unit();
  model["signature"] = signature;
  model["labels"] = { { "faces", faceLabels.size() }, { "similar", FacesWith(faceLabels, 1) },
    { "dissimilar", FacesWith(faceLabels, 2) } };
  Json sets = Json::array();
  for (const RelationSet& set : this->Sets)
  {
    Json bumps = Json::array();
    for (const Bump& bump : set.Bumps)
    {
      bumps.push_back({ bump.Vertex, bump.Center, bump.Offset, bump.Width });
    }
    sets.push_back({ { "gridScale", set.GridScale }, { "scale", set.Scale },
      { "interval", { set.IntervalMin, set.IntervalMax } }, { "similar", set.Similar },
      { "dissimilar", set.Dissimilar }, { "bumps", bumps } });
  }
  model["relationSets"] = sets;

  WriteTextAtomically(path, model.dump(1) + "\n");
}

void SimilarityModel::Load(const std::string& path, int numberOfFaces, std::vector<int>& faceLabels)
{
  if (!this->HasSignature())
  {
    throw Error("no signature to check the model against");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error("cannot open the model file '" + path + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  const MultiScaleSignature& S = this->Perturbed;
  std::vector<RelationSet> sets;
  std::vector<int> labels(static_cast<size_t>(numberOfFaces), 0);
  try
  {
    const Json model = Json::parse(text.str());
    if (!model.is_object() || model.value("format", std::string()) != FormatName)
    {
      throw Error("it is not a SelfSim similarity model (no \"format\": \"" +
        std::string(FormatName) + "\")");
    }
    const Json& version = Field(model, "version", "the model");
    if (!version.is_number_integer() || version.get<int>() < 1 ||
      version.get<int>() > FormatVersion)
    {
      throw Error("its version " + version.dump() + " is not one this SelfSim reads (1 to " +
        std::to_string(FormatVersion) + ")");
    }
    const Json& signature = Field(model, "signature", "the model");
    const int vertices = Index(Field(signature, "vertices", "the signature"),
      std::numeric_limits<int>::max(), "the signature's vertex count");
    if (vertices != S.NumberOfVertices())
    {
      throw Error("it was made for a mesh of " + std::to_string(vertices) +
        " vertices; this one has " + std::to_string(S.NumberOfVertices()));
    }
    const Json& name = Field(signature, "name", "the signature");
    if (!name.is_string() || name.get<std::string>() != S.Name())
    {
      throw Error("it was made for the signature " + name.dump() + ", not '" + S.Name() + "'");
    }
    const Json& checksum = Field(signature, "checksum", "the signature");
    if (!checksum.is_string() || checksum.get<std::string>() != Hex(S.Checksum()))
    {
      throw Error("its signature checksum " + checksum.dump() + " differs from this signature's (" +
        Hex(S.Checksum()) +
        "): another mesh, or the signature was recomputed with other parameters");
    }
    const Json& kind = Field(signature, "kind", "the signature");
    const Json& scales = Field(signature, "scales", "the signature");
    if (!kind.is_string() || kind.get<std::string>() != ScaleKindName(S.Kind()) ||
      !scales.is_array() || static_cast<int>(scales.size()) != S.NumberOfScales())
    {
      throw Error("its scales differ from the signature's");
    }
    for (int j = 0; j < S.NumberOfScales(); ++j)
    {
      if (Number(scales[static_cast<size_t>(j)], "scale") != S.Scales()[j])
      {
        throw Error("its scales differ from the signature's");
      }
    }
    const Json& labelBlock = Field(model, "labels", "the model");
    const Json& faces = Field(labelBlock, "faces", "the labels");
    if (!faces.is_number_integer() || faces.get<long long>() != numberOfFaces)
    {
      throw Error("its labels are for " + faces.dump() + " faces; the mesh has " +
        std::to_string(numberOfFaces));
    }
    for (int label = 1; label <= 2; ++label)
    {
      const char* key = label == 1 ? "similar" : "dissimilar";
      for (int f :
        Indices(Field(labelBlock, key, "the labels"), numberOfFaces, std::string("labels.") + key))
      {
        if (labels[static_cast<size_t>(f)] != 0)
        {
          throw Error("face " + std::to_string(f) + " is labeled twice");
        }
        labels[static_cast<size_t>(f)] = label;
      }
    }
    const Json& list = Field(model, "relationSets", "the model");
    if (!list.is_array())
    {
      throw Error("\"relationSets\" is not a list");
    }
    const double lowest = S.Grid()[0], highest = S.Grid()[S.NumberOfScales() - 1];
    for (size_t k = 0; k < list.size(); ++k)
    {
      const std::string where = "relation set " + std::to_string(k);
      const Json& item = list[k];
      RelationSet set;
      set.GridScale = Number(Field(item, "gridScale", where), where + " gridScale");
      set.Scale = Number(Field(item, "scale", where), where + " scale");
      if (set.GridScale < lowest || set.GridScale > highest)
      {
        throw Error(where + " has a scale outside the signature's");
      }
      const Json& interval = Field(item, "interval", where);
      if (!interval.is_array() || interval.size() != 2)
      {
        throw Error(where + " interval is not two numbers");
      }
      set.IntervalMin = Number(interval[0], where + " interval");
      set.IntervalMax = Number(interval[1], where + " interval");
      set.Similar = Indices(Field(item, "similar", where), vertices, where + " similar");
      set.Dissimilar = Indices(Field(item, "dissimilar", where), vertices, where + " dissimilar");
      const Json& bumps = Field(item, "bumps", where);
      if (!bumps.is_array())
      {
        throw Error(where + " bumps is not a list");
      }
      for (size_t b = 0; b < bumps.size(); ++b)
      {
        const Json& bump = bumps[b];
        const std::string what = where + " bump " + std::to_string(b);
        if (!bump.is_array() || bump.size() != 4)
        {
          throw Error(what + " is not [vertex, centre, offset, width]");
        }
        Bump parsed;
        parsed.Vertex = Index(bump[0], vertices, what + " vertex");
        parsed.Center = Number(bump[1], what + " centre");
        parsed.Offset = Number(bump[2], what + " offset");
        parsed.Width = Number(bump[3], what + " width");
        if (!(parsed.Width > 0.0))
        {
          throw Error(what + " has a width that is not positive");
        }
        set.Bumps.push_back(parsed);
      }
      sets.push_back(std::move(set));
    }
  }
  catch (const std::exception& error)
  {
    throw Error("the model file '" + path + "' was not loaded: " + error.what());
  }
  this->Sets = std::move(sets);
  this->ApplyCommittedBumps();
  faceLabels = std::move(labels);
}
} // namespace selfsim
