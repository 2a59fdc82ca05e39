// cv::sec - Semantic Event Chains, action ontology, affordance and planning.
#ifndef OPENCV_SEC_HPP
#define OPENCV_SEC_HPP

/**
@defgroup sec Semantic Event Chains: scene graphs, action ontology, affordance and planning

The symbolic action side of the thesis "From low level perception towards high level action",
chapter 3:

- scene graphs of touching relations, the Semantic Event Matrix (SEM), the Semantic Event Chain (SEC)
  and the Enriched SEC with unit pose vectors (thesis 3.2.2, 3.2.3, Eq. 3.2-3.5): cv::sec::Scene,
  cv::sec::SemanticEventMatrix, cv::sec::SemanticEventChain, cv::sec::EnrichedSemanticEventMatrix,
  cv::sec::EnrichedSemanticEventChain;
- decomposition of a scene around a *main* object into the three subgraph types of Fig. 3.9
  (thesis 3.2.4): cv::sec::decomposeAround;
- the action ontology as data (Tables 3.1-3.4, 3.2.1, 3.2.6): cv::sec::Ontology;
- affordance of a scene for a choice of main / primary / secondary (thesis 3.2.5, Table 3.8):
  cv::sec::evaluateAffordance;
- the tree-search planner of 3.2.6 / Fig. 3.12 with loop cutting, maximum length and ranking:
  cv::sec::planSec, the symbolic layer above it (Fig. 3.22): cv::sec::SymbolicRules, and execution
  monitoring with replanning (Fig. 3.11): cv::sec::ExecutionMonitor;
- export of the same task as PDDL: cv::sec::writePddl;
- generated cluttered scenes for benchmarks: cv::sec::makeClutteredScene.

The types are plain (names, ids, small matrices) so that a perception front end (point-cloud
segmentation, later issue) can fill a cv::sec::Scene directly.
*/

#include "opencv2/sec/scene.hpp"
#include "opencv2/sec/event_chain.hpp"
#include "opencv2/sec/subgraph.hpp"
#include "opencv2/sec/ontology.hpp"
#include "opencv2/sec/affordance.hpp"
#include "opencv2/sec/simulator.hpp"
#include "opencv2/sec/planner.hpp"
#include "opencv2/sec/symbolic.hpp"
#include "opencv2/sec/monitor.hpp"
#include "opencv2/sec/pddl.hpp"
#include "opencv2/sec/scene_generator.hpp"

#endif
