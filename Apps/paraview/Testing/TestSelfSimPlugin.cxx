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
#include <vtkSMParaViewPipelineController.h>
#include <vtkSMPluginManager.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMReaderFactory.h>
#include <vtkSMWriterFactory.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSession.h>
#include <vtkSMSessionProxyManager.h>
#include <vtkSMSourceProxy.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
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

    // File > Save Data and File > Open: each SelfSim extension has one writer and one reader,
    // SelfSim's, and the mesh comes back whole.
    const char* formats[][3] = { { "creature.off", "SelfSimOFFWriter", "SelfSimOFFReader" },
      { "creature.gii", "SelfSimGIfTIWriter", "SelfSimGIfTIReader" },
      { "lh.white", "SelfSimFreeSurferSurfaceWriter", "SelfSimFreeSurferSurfaceReader" } };
    for (const auto& format : formats)
    {
      const std::string path = std::string(argv[3]) + "/" + format[0];
      vtkSmartPointer<vtkSMProxy> writer;
      writer.TakeReference(manager->GetWriterFactory()->CreateWriter(path.c_str(), reader, 0));
      Check(writer && std::string(writer->GetXMLName()) == format[1],
        std::string("Save Data of ") + format[0] + " picks " + format[1] + " (" +
          (writer ? writer->GetXMLName() : "none") + ")");
      if (!writer)
      {
        continue;
      }
      writer->UpdateVTKObjects();
      vtkSMSourceProxy::SafeDownCast(writer)->UpdatePipeline();
      vtkSMReaderFactory* readers = manager->GetReaderFactory();
      const bool known = readers->CanReadFile(path.c_str(), session);
      const std::string readerName = known ? readers->GetReaderName() : "none";
      Check(readerName == format[2],
        std::string("Open of ") + format[0] + " picks " + format[2] + " (" + readerName + ")");
      if (!known)
      {
        continue;
      }
      vtkSmartPointer<vtkSMSourceProxy> back =
        Make(proxies, readers->GetReaderGroup(), readerName.c_str());
      vtkSMPropertyHelper(back, "FileName").Set(path.c_str());
      back->UpdateVTKObjects();
      back->UpdatePipeline();
      Check(back->GetDataInformation(0)->GetNumberOfPoints() == points &&
          back->GetDataInformation(0)->GetNumberOfCells() ==
            reader->GetDataInformation(0)->GetNumberOfCells(),
        std::string(format[0]) + " read back with every point and face");
    }

    // The labels made the ParaView way: threshold selections of the creature's Part array
    // (what Find Data makes) through two SelfSim Label Selected Faces, the same faces as the
    // labeled file's.
    vtkSmartPointer<vtkSMSourceProxy> plain = Make(proxies, "sources", "SelfSimMeshReader");
    vtkSMPropertyHelper(plain, "FileName").Set(argv[2]);
    plain->UpdateVTKObjects();
    vtkSmartPointer<vtkSMSourceProxy> labeled = plain;
    const double parts[2][2] = { { 0.5, 1.5 }, { 4.5, 5.5 } };
    for (int value = 1; value <= 2; ++value)
    {
      vtkSmartPointer<vtkSMSourceProxy> threshold =
        Make(proxies, "sources", "ThresholdSelectionSource");
      Check(threshold != nullptr, "ParaView's threshold selection source");
      if (!threshold)
      {
        break;
      }
      vtkSMPropertyHelper(threshold, "FieldType").Set(1); // points
      vtkSMPropertyHelper(threshold, "ArrayName").Set("Part");
      vtkSMPropertyHelper(threshold, "Thresholds").Set(parts[value - 1], 2);
      threshold->UpdateVTKObjects();
      vtkSmartPointer<vtkSMSourceProxy> label =
        Make(proxies, "filters", "SelfSimLabelSelectedCells");
      vtkSMPropertyHelper(label, "Input").Set(labeled);
      vtkSMPropertyHelper(label, "Selection").Set(threshold);
      vtkSMPropertyHelper(label, "LabelValue").Set(value);
      label->UpdateVTKObjects();
      label->UpdatePipeline();
      labeled = label;
    }
    // As in the GUI: faces selected on the reader's output (its selection input), then the
    // filter made through the pipeline controller: its Selection starts as that selection
    // (ParaView's initialisation helper named in the XML).
    {
      vtkSmartPointer<vtkSMSourceProxy> picked = Make(proxies, "sources", "IDSelectionSource");
      const vtkIdType ids[] = { 0, 0, 0, 7, 0, 11 }; // (process, id) pairs: cells 0, 7, 11
      vtkSMPropertyHelper(picked, "IDs").Set(ids, 6);
      vtkSMPropertyHelper(picked, "FieldType").Set(0); // cells
      picked->UpdateVTKObjects();
      vtkSMSourceProxy::SafeDownCast(plain)->SetSelectionInput(0, picked, 0);
      vtkNew<vtkSMParaViewPipelineController> controller;
      vtkSmartPointer<vtkSMSourceProxy> fromView =
        Make(proxies, "filters", "SelfSimLabelSelectedCells");
      controller->PreInitializeProxy(fromView);
      vtkSMPropertyHelper(fromView, "Input").Set(plain);
      controller->PostInitializeProxy(fromView);
      fromView->UpdateVTKObjects();
      fromView->UpdatePipeline();
      vtkSMProxy* copied = vtkSMPropertyHelper(fromView, "Selection").GetAsProxy();
      auto* out = vtkPolyData::SafeDownCast(
        vtkAlgorithm::SafeDownCast(fromView->GetClientSideObject())->GetOutputDataObject(0));
      vtkDataArray* count = out ? out->GetFieldData()->GetArray("LabeledCellCount") : nullptr;
      vtkDataArray* marks = out ? out->GetCellData()->GetArray("Label") : nullptr;
      Check(copied != nullptr && copied != picked && count && count->GetTuple1(0) == 3.0 && marks &&
          marks->GetTuple1(7) == 1.0 && marks->GetTuple1(1) == 0.0,
        "a filter made on a selected source starts from a copy of that selection (3 faces)");
      vtkSMSourceProxy::SafeDownCast(plain)->CleanSelectionInputs(0);
    }
    auto* byProxies = vtkPolyData::SafeDownCast(
      vtkAlgorithm::SafeDownCast(labeled->GetClientSideObject())->GetOutputDataObject(0));
    vtkNew<vtkXMLPolyDataReader> labeledFile;
    labeledFile->SetFileName(mesh.c_str());
    labeledFile->Update();
    vtkDataArray* proxyLabels = byProxies ? byProxies->GetCellData()->GetArray("Label") : nullptr;
    vtkDataArray* fileLabels = labeledFile->GetOutput()->GetCellData()->GetArray("Label");
    bool sameLabels = proxyLabels && fileLabels &&
      proxyLabels->GetNumberOfTuples() == fileLabels->GetNumberOfTuples();
    vtkIdType labeledFaces = 0;
    for (vtkIdType c = 0; sameLabels && c < fileLabels->GetNumberOfTuples(); ++c)
    {
      sameLabels = proxyLabels->GetTuple1(c) == fileLabels->GetTuple1(c);
      labeledFaces += fileLabels->GetTuple1(c) != 0.0 ? 1 : 0;
    }
    Check(sameLabels && labeledFaces > 200,
      "Label Selected Faces from threshold selections: the labeled file's " +
        std::to_string(labeledFaces) + " labeled faces, cell for cell");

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
    // Made as the GUI makes them (the pipeline controller fills the properties from their
    // domains), without naming any array: the filters' own defaults stay and the segments are
    // the same as with the arrays named.
    {
      vtkNew<vtkSMParaViewPipelineController> controller;
      auto made = [&](const char* name, vtkSMProxy* input)
      {
        vtkSmartPointer<vtkSMSourceProxy> proxy = Make(proxies, "filters", name);
        controller->PreInitializeProxy(proxy);
        vtkSMPropertyHelper(proxy, "Input").Set(input);
        controller->PostInitializeProxy(proxy);
        proxy->UpdateVTKObjects();
        proxy->UpdatePipeline();
        return proxy;
      };
      vtkSmartPointer<vtkSMSourceProxy> guiMap = made("SelfSimSimilarityMap", ssds);
      vtkSmartPointer<vtkSMSourceProxy> guiSegments = made("SelfSimMinCutSegmentation", guiMap);
      Check(std::string(vtkSMPropertyHelper(guiMap, "SignatureArrayName").GetAsString()).empty() &&
          std::string(vtkSMPropertyHelper(guiMap, "LabelArrayName").GetAsString()) == "Label",
        "the GUI's similarity map keeps the filter's array defaults");
      auto* expected = vtkPolyData::SafeDownCast(
        vtkAlgorithm::SafeDownCast(segments->GetClientSideObject())->GetOutputDataObject(0));
      auto* found = vtkPolyData::SafeDownCast(
        vtkAlgorithm::SafeDownCast(guiSegments->GetClientSideObject())->GetOutputDataObject(0));
      vtkDataArray* a = expected ? expected->GetCellData()->GetArray("SegmentId") : nullptr;
      vtkDataArray* b = found ? found->GetCellData()->GetArray("SegmentId") : nullptr;
      bool equal = a && b && a->GetNumberOfTuples() == b->GetNumberOfTuples();
      for (vtkIdType c = 0; equal && c < a->GetNumberOfTuples(); ++c)
      {
        equal = a->GetTuple1(c) == b->GetTuple1(c);
      }
      Check(equal, "the GUI-made map and segmentation give the same segments");
    }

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
