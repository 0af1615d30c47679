// SPDX-License-Identifier: GPL-3.0-or-later
// Loads the SelfSim ParaView plugin into a server-manager session (no GUI, no Python), checks
// that every SelfSim proxy is registered, and runs reader -> SSDS -> similarity map -> min-cut
// segmentation from proxies on the bundled creature (Data/creature.vtp, one finger labeled
// similar and one toe dissimilar, written to SCRATCH first), checking the output arrays through
// the data information and the fingers found through the pipeline's objects.
//
// Usage: TestSelfSimPlugin PLUGIN.so CREATURE.vtp SCRATCH_FOLDER [GROUP/PROXY …]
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
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkAlgorithm.h>
#include <vtkMinCutSegmentation.h>
#include <vtkSimilarityMap.h>
#include <vtkSmoothShapeDiameterSignature.h>

#include "SelfSimPluginTesting.h"

#include <map>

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
  if (argc < 4)
  {
    std::cerr << "usage: TestSelfSimPlugin PLUGIN.so CREATURE.vtp SCRATCH_FOLDER\n";
    return 2;
  }
  const std::string plugin = argv[1];
  const std::string mesh = selfsim_plugin_testing::LabeledCreature(argv[2], argv[3]);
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
    // Every proxy of the XML files (GROUP/NAME arguments) is registered and can be created, its
    // properties pushed to a new object of its class.
    for (int a = 4; a < argc; ++a)
    {
      const std::string entry = argv[a];
      const std::string group = entry.substr(0, entry.find('/'));
      const std::string name = entry.substr(entry.find('/') + 1);
      vtkSmartPointer<vtkSMSourceProxy> proxy = Make(proxies, group.c_str(), name.c_str());
      if (proxy)
      {
        proxy->UpdateVTKObjects();
      }
      Check(proxy != nullptr && proxy->GetClientSideObject() != nullptr,
        "proxy " + entry + " is created with its object");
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
    vtkSMPropertyHelper(ssds, "NumberOfScales").Set(20);
    ssds->UpdateVTKObjects();
    ssds->UpdatePipeline();
    vtkPVDataInformation* information = ssds->GetDataInformation(0);
    vtkPVArrayInformation* signature =
      information->GetPointDataInformation()->GetArrayInformation("SSDS");
    Check(signature && signature->GetNumberOfComponents() == 20 &&
        information->GetNumberOfPoints() == points,
      "SSDS: a point array of 20 scales on every point");

    vtkSmartPointer<vtkSMSourceProxy> map = Make(proxies, "filters", "SelfSimSimilarityMap");
    vtkSMPropertyHelper(map, "Input").Set(ssds);
    vtkSMPropertyHelper(map, "SignatureArrayName").Set("SSDS");
    vtkSMPropertyHelper(map, "LabelArrayName").Set("Label");
    map->UpdateVTKObjects();
    map->UpdatePipeline();
    vtkPVArrayInformation* similar =
      map->GetDataInformation(0)->GetPointDataInformation()->GetArrayInformation("Similar");
    Check(similar && similar->GetNumberOfComponents() == 1, "the similarity map writes Similar");
    // The fingers found (builtin session: the pipeline's objects are in this process).
    auto* mapped = vtkPolyData::SafeDownCast(
      vtkAlgorithm::SafeDownCast(map->GetClientSideObject())->GetOutputDataObject(0));
    vtkDataArray* flags = mapped ? mapped->GetPointData()->GetArray("Similar") : nullptr;
    vtkDataArray* part = mapped ? mapped->GetPointData()->GetArray("Part") : nullptr;
    double both = 0.0, either = 0.0;
    for (vtkIdType v = 0; flags && part && v < mapped->GetNumberOfPoints(); ++v)
    {
      const bool finger = part->GetTuple1(v) >= 1.0 && part->GetTuple1(v) <= 4.0;
      const bool found = flags->GetTuple1(v) == 1.0;
      both += finger && found ? 1.0 : 0.0;
      either += finger || found ? 1.0 : 0.0;
    }
    const double iou = either > 0.0 ? both / either : 0.0;
    Check(iou >= 0.75, "one finger labeled: the fingers found with IoU " + std::to_string(iou));

    vtkSmartPointer<vtkSMSourceProxy> segments =
      Make(proxies, "filters", "SelfSimMinCutSegmentation");
    vtkSMPropertyHelper(segments, "Input").Set(map);
    segments->UpdateVTKObjects();
    segments->UpdatePipeline();
    vtkPVArrayInformation* segmentId =
      segments->GetDataInformation(0)->GetCellDataInformation()->GetArrayInformation("SegmentId");
    Check(segmentId != nullptr, "the segmentation writes SegmentId");
    // The same filters run directly give the same segments, cell for cell.
    vtkNew<vtkXMLPolyDataReader> direct;
    direct->SetFileName(mesh.c_str());
    vtkNew<vtkSmoothShapeDiameterSignature> directSsds;
    directSsds->SetInputConnection(direct->GetOutputPort());
    directSsds->SetNumberOfScales(20);
    vtkNew<vtkSimilarityMap> directMap;
    directMap->SetInputConnection(directSsds->GetOutputPort());
    directMap->SetSignatureArrayName("SSDS");
    vtkNew<vtkMinCutSegmentation> directSegments;
    directSegments->AddInputConnection(directMap->GetOutputPort());
    directSegments->Update();
    vtkDataArray* reference = directSegments->GetOutput()->GetCellData()->GetArray("SegmentId");
    auto* segmented = vtkPolyData::SafeDownCast(
      vtkAlgorithm::SafeDownCast(segments->GetClientSideObject())->GetOutputDataObject(0));
    vtkDataArray* actual = segmented ? segmented->GetCellData()->GetArray("SegmentId") : nullptr;
    bool same =
      reference && actual && reference->GetNumberOfTuples() == actual->GetNumberOfTuples();
    std::map<int, int> sizes;
    for (vtkIdType c = 0; same && c < actual->GetNumberOfTuples(); ++c)
    {
      same = reference->GetTuple1(c) == actual->GetTuple1(c);
      ++sizes[static_cast<int>(actual->GetTuple1(c))];
    }
    Check(same, "the proxies' segments are the filters' own, cell for cell");
    int large = 0;
    for (const auto& entry : sizes)
    {
      large += entry.first >= 0 && entry.second >= 500 ? 1 : 0;
    }
    Check(large >= 4,
      "at least the four fingers as segments of 500 faces or more (" + std::to_string(large) + ")");
  }
  vtkInitializationHelper::Finalize();
  std::cout << (failures ? "FAILED" : "PASSED") << "\n";
  return failures ? 1 : 0;
}
