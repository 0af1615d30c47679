<?xml version="1.0" ?>
<!-- GUI events for ParaView's test player: select the SimilarityMap (builtin / reader / SSDS /
     map) in the Pipeline Browser, so that the Properties panel shows the SelfSim filter's
     properties (paraview.gui, scripts/paraview-screenshot.sh). -->
<pqevents>
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress"
    arguments="1,1,0,50,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease"
    arguments="1,0,0,50,8,/0:0/0:0/0:0/0:0" />
</pqevents>
