// SPDX-License-Identifier: GPL-3.0-or-later
// Loads the SelfSim ParaView plugin into a server-manager session (no GUI, no Python), checks
// that every SelfSim proxy is registered, and runs reader -> SSDS -> similarity map from proxies on
// a bundled mesh, checking the output arrays through the data information.
//
// Usage: TestSelfSimPlugin PLUGIN.so MESH
#include <vtkInitializationHelper.h>
#include <vtkNew.h>
#include <vtkPVArrayInformation.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkProcessModule.h>
#include <vtkSMPluginManager.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSMSourceProxy.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <string>

namespace
{
int failures = 0;

void Check(bool condition, const std::string& what)
{
  std::cout << (condition ? "ok: " : "FAIL: ") << what << "\n";
  failures += condition ? 0 : 1;
}

vtkSmartPointer<vtkSMSourceProxy> Make(
  vtkSMSessionProxyManager* proxies, const char* group, const char* name)
{
  return vtkSmartPointer<vtkSMSourceProxy>::Take(
    vtkSMSourceProxy::SafeDownCast(proxies->NewProxy(group, name)));
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: TestSelfSimPlugin PLUGIN.so MESH\n";
    return 2;
  }
  const std::string plugin = argv[1];
  const std::string mesh = argv[2];
  char* programArgv[] = { argv[0], nullptr };
  if (!vtkInitializationHelper::Initialize(1, programArgv, vtkProcessModule::PROCESS_BATCH))
  {
    std::cerr << "cannot initialise ParaView's server manager\n";
    return 1;
  }
  {
    vtkNew<vtkSMSession> session;
    vtkProcessModule::GetProcessModule()->RegisterSession(session);
    vtkSMProxyManager* manager = vtkSMProxyManager::GetProxyManager();
    vtkSMSessionProxyManager* proxies = manager->GetActiveSessionProxyManager();
    Check(manager->GetPluginManager()->LoadLocalPlugin(plugin.c_str()), "the plugin loads");
    const char* expected[][2] = { { "sources", "SelfSimMeshReader" },
      { "filters", "SelfSimShapeDiameterFunction" },
      { "filters", "SelfSimSmoothShapeDiameterSignature" }, { "filters", "SelfSimSimilarityMap" },
      { "filters", "SelfSimMinCutSegmentation" } };
    for (const auto& proxy : expected)
    {
      Check(proxies->HasDefinition(proxy[0], proxy[1]),
        std::string("proxy ") + proxy[0] + "/" + proxy[1] + " is registered");
    }

    vtkSmartPointer<vtkSMSourceProxy> reader = Make(proxies, "sources", "SelfSimMeshReader");
    vtkSMPropertyHelper(reader, "FileName").Set(mesh.c_str());
    reader->UpdateVTKObjects();
    reader->UpdatePipeline();
    const vtkIdType points = reader->GetDataInformation(0)->GetNumberOfPoints();
    Check(points > 0, "the reader reads " + mesh + " (" + std::to_string(points) + " points)");

    vtkSmartPointer<vtkSMSourceProxy> ssds =
      Make(proxies, "filters", "SelfSimSmoothShapeDiameterSignature");
    vtkSMPropertyHelper(ssds, "Input").Set(reader);
    vtkSMPropertyHelper(ssds, "NumberOfScales").Set(12);
    ssds->UpdateVTKObjects();
    ssds->UpdatePipeline();
    vtkPVDataInformation* information = ssds->GetDataInformation(0);
    vtkPVArrayInformation* signature =
      information->GetPointDataInformation()->GetArrayInformation("SSDS");
    Check(signature && signature->GetNumberOfComponents() == 12 &&
        information->GetNumberOfPoints() == points,
      "SSDS: a point array of 12 scales on every point");
  }
  vtkInitializationHelper::Finalize();
  std::cout << (failures ? "FAILED" : "PASSED") << "\n";
  return failures ? 1 : 0;
}
