// SPDX-License-Identifier: GPL-3.0-or-later
// Writes a ParaView state (.pvsm) of the plugin at work: the bundled creature (one finger labeled
// similar, one toe dissimilar) through SelfSim Mesh Reader -> SSDS -> Similarity Map, shown in two
// render views, one above the other: the SSDS at one of its 20 scales and the similarity map.
// `paraview --plugins=SelfSimPlugin --state=FILE` opens it (the paraview.gui test, and
// scripts/paraview-screenshot.sh for the README's picture).
//
// Usage: SelfSimPluginScene PLUGIN.so CREATURE.vtp SCRATCH_FOLDER STATE.pvsm
#include <vtkInitializationHelper.h>
#include <vtkNew.h>
#include <vtkPVArrayInformation.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkProcessModule.h>
#include <vtkSMPVRepresentationProxy.h>
#include <vtkSMParaViewPipelineControllerWithRendering.h>
#include <vtkSMPluginManager.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSMSourceProxy.h>
#include <vtkSMTransferFunctionProxy.h>
#include <vtkSMViewProxy.h>
#include <vtkSMViewLayoutProxy.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "SelfSimPluginTesting.h"

namespace
{
// A new proxy initialised as the GUI does it; a filter gets its input in between, so that
// initialising it does not run it without one.
vtkSmartPointer<vtkSMProxy> Make(vtkSMSessionProxyManager* proxies, const char* group,
  const char* name, vtkSMParaViewPipelineController* controller, vtkSMProxy* input = nullptr)
{
  vtkSmartPointer<vtkSMProxy> proxy;
  proxy.TakeReference(proxies->NewProxy(group, name));
  if (proxy)
  {
    controller->PreInitializeProxy(proxy);
    if (input)
    {
      vtkSMPropertyHelper(proxy, "Input").Set(input);
    }
    controller->PostInitializeProxy(proxy);
  }
  return proxy;
}

// Colours the representation by a point array of the source with a preset colour map over the
// array's range, and shows its scalar bar.
void Colour(vtkSMProxy* representation, vtkSMViewProxy* view, vtkSMSourceProxy* source,
  const char* array, int component, const char* preset)
{
  vtkSMPVRepresentationProxy::SetScalarColoring(
    representation, array, vtkDataObject::POINT, component);
  vtkSMProxy* colours = vtkSMPropertyHelper(representation, "LookupTable").GetAsProxy();
  vtkSMTransferFunctionProxy::ApplyPreset(colours, preset, false);
  double range[2] = { 0.0, 1.0 };
  source->GetDataInformation(0)
    ->GetPointDataInformation()
    ->GetArrayInformation(array)
    ->GetComponentRange(component, range);
  vtkSMTransferFunctionProxy::RescaleTransferFunction(colours, range[0], range[1]);
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(representation, view, true);
  representation->UpdateVTKObjects();
}

// The whole mesh seen along -z with y up, the same in both views (wide views, one above the
// other: the creature is long in x).
void Look(vtkSMViewProxy* view, const double bounds[6])
{
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double size = std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  const double position[3] = { centre[0], centre[1], centre[2] + 0.95 * size };
  const double up[3] = { 0.0, 1.0, 0.0 };
  vtkSMPropertyHelper(view, "CameraPosition").Set(position, 3);
  vtkSMPropertyHelper(view, "CameraFocalPoint").Set(centre, 3);
  vtkSMPropertyHelper(view, "CameraViewUp").Set(up, 3);
  view->UpdateVTKObjects();
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 5)
  {
    std::cerr << "usage: SelfSimPluginScene PLUGIN.so CREATURE.vtp SCRATCH_FOLDER STATE.pvsm\n";
    return 2;
  }
  // The state names the file; absolute, so that ParaView finds it from any working folder.
  const std::string mesh =
    std::filesystem::absolute(selfsim_plugin_testing::LabeledCreature(argv[2], argv[3])).string();
  char* programArgv[] = { argv[0], nullptr };
  if (!vtkInitializationHelper::Initialize(1, programArgv, vtkProcessModule::PROCESS_BATCH))
  {
    std::cerr << "cannot initialise ParaView's server manager\n";
    return 1;
  }
  bool saved = false;
  {
    vtkNew<vtkSMSession> session;
    vtkProcessModule::GetProcessModule()->RegisterSession(session);
    vtkSMProxyManager* manager = vtkSMProxyManager::GetProxyManager();
    vtkSMSessionProxyManager* proxies = manager->GetActiveSessionProxyManager();
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    controller->InitializeSession(session);
    if (!manager->GetPluginManager()->LoadLocalPlugin(argv[1]))
    {
      std::cerr << "cannot load " << argv[1] << "\n";
      return 1;
    }

    vtkSmartPointer<vtkSMProxy> reader;
    reader.TakeReference(proxies->NewProxy("sources", "SelfSimMeshReader"));
    controller->PreInitializeProxy(reader);
    vtkSMPropertyHelper(reader, "FileName").Set(mesh.c_str());
    controller->PostInitializeProxy(reader);
    reader->UpdateVTKObjects();
    controller->RegisterPipelineProxy(reader, "creature_labeled.vtp");

    vtkSmartPointer<vtkSMProxy> ssds =
      Make(proxies, "filters", "SelfSimSmoothShapeDiameterSignature", controller, reader);
    vtkSMPropertyHelper(ssds, "NumberOfScales").Set(20);
    ssds->UpdateVTKObjects();
    controller->RegisterPipelineProxy(ssds, "SSDS");

    vtkSmartPointer<vtkSMProxy> map =
      Make(proxies, "filters", "SelfSimSimilarityMap", controller, ssds);
    vtkSMPropertyHelper(map, "SignatureArrayName").Set("SSDS");
    vtkSMPropertyHelper(map, "LabelArrayName").Set("Label");
    map->UpdateVTKObjects();
    controller->RegisterPipelineProxy(map, "SimilarityMap");
    auto* mapSource = vtkSMSourceProxy::SafeDownCast(map);
    mapSource->UpdatePipeline();
    vtkPVDataSetAttributesInformation* arrays =
      mapSource->GetDataInformation(0)->GetPointDataInformation();
    if (!arrays->GetArrayInformation("Similar") || !arrays->GetArrayInformation("SSDS") ||
      arrays->GetArrayInformation("SSDS")->GetNumberOfComponents() != 20)
    {
      std::cerr << "FAIL: the similarity map's output lacks Similar or the SSDS of 20 scales\n";
      return 1;
    }

    // Two render views in one layout.
    vtkSMViewProxy* views[2];
    vtkSmartPointer<vtkSMProxy> viewProxies[2];
    for (int v = 0; v < 2; ++v)
    {
      viewProxies[v] = Make(proxies, "views", "RenderView", controller);
      views[v] = vtkSMViewProxy::SafeDownCast(viewProxies[v]);
      controller->RegisterViewProxy(views[v], v == 0 ? "SSDS, scale 10 of 20" : "Similar");
    }
    controller->AssignViewToLayout(views[0]);
    vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(views[0]);
    const int first = layout->SplitVertical(0, 0.5);
    layout->AssignView(first + 1, views[1]);

    // Above: the signature at one of its scales; below: the vertices found similar.
    vtkSMProxy* top = controller->Show(mapSource, 0, views[0]);
    vtkSMProxy* bottom = controller->Show(mapSource, 0, views[1]);
    Colour(top, views[0], mapSource, "SSDS", 9, "Viridis (matplotlib)");
    Colour(bottom, views[1], mapSource, "Similar", 0, "Cool to Warm");
    double bounds[6];
    mapSource->GetDataInformation(0)->GetBounds(bounds);
    for (vtkSMViewProxy* view : views)
    {
      Look(view, bounds);
    }
    saved = proxies->SaveXMLState(argv[4]);
  }
  vtkInitializationHelper::Finalize();
  std::cout << (saved ? "PASSED: wrote " : "FAIL: could not write ") << argv[4] << "\n";
  return saved ? 0 : 1;
}
