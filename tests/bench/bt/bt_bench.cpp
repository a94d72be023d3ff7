// The engine benchmark of tests/bench/bt/trees/README.md, with BehaviorTree.CPP 4.10's medians
// from the same machine class in the comments. Run from a Release build:
//   build/release/tests/bench/bt/bt_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "bench_leaves.hpp"
#include "bt/xml/tree_loader.hpp"
#include "bt/xml/xml_document.hpp"

namespace talon::bench {
namespace {

std::string ReadTree(const std::string& name) {
  std::ifstream file(std::string(TALON_BT_BENCH_TREES) + "/" + name);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

bt::NodeFactory& BenchFactory() {
  static bt::NodeFactory factory = [] {
    bt::NodeFactory made;
    RegisterBenchLeaves(made);
    return made;
  }();
  return factory;
}

bt::Tree Load(const std::string& name) {
  return bt::TreeLoader(BenchFactory()).LoadText(ReadTree(name), {}, name);
}

void TickLoop(benchmark::State& state, bt::Tree& tree) {
  double now_s = 0.0;
  for (auto _ : state) {
    now_s += 0.01;
    benchmark::DoNotOptimize(tree.TickOnce(now_s));
  }
  state.counters["checksum"] =
      static_cast<double>(GlobalCounters().ticks % 1000003 + GlobalCounters().checksum % 1000003);
}

// Per port operation: each tick of these trees does 1000 reads or writes.
void PerOperationLoop(benchmark::State& state, bt::Tree& tree) {
  TickLoop(state, tree);
  state.counters["per_op"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1000.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// BT.CPP 4.10: 22.1 us.
void seq100_tick(benchmark::State& state) {
  bt::Tree tree = Load("seq100.xml");
  TickLoop(state, tree);
}
BENCHMARK(seq100_tick);

// BT.CPP 4.10: 21.9 us.
void seq100_builtin_tick(benchmark::State& state) {
  bt::Tree tree = Load("seq100_builtin.xml");
  TickLoop(state, tree);
}
BENCHMARK(seq100_builtin_tick);

class RecordingObserver : public bt::TreeObserver {
 public:
  struct Change {
    int uid;
    bt::NodeStatus previous;
    bt::NodeStatus next;
    double time_s;
  };
  void OnStatusChange(const bt::TreeNode& node, bt::NodeStatus previous, bt::NodeStatus next,
                      double time_s) override {
    changes.push_back(Change{node.uid(), previous, next, time_s});
  }
  std::vector<Change> changes;
};

// BT.CPP 4.10: 40 us.
void seq100_tick_trace(benchmark::State& state) {
  bt::Tree tree = Load("seq100.xml");
  RecordingObserver observer;
  observer.changes.reserve(1024);
  tree.AddObserver(observer);
  double now_s = 0.0;
  std::size_t recorded = 0;
  for (auto _ : state) {
    observer.changes.clear();
    now_s += 0.01;
    benchmark::DoNotOptimize(tree.TickOnce(now_s));
    recorded += observer.changes.size();
  }
  state.counters["changes_per_tick"] =
      static_cast<double>(recorded) / static_cast<double>(state.iterations());
}
BENCHMARK(seq100_tick_trace);

// BT.CPP 4.10: 560 ns.
void reactive_tick(benchmark::State& state) {
  bt::Tree tree = Load("reactive.xml");
  TickLoop(state, tree);
}
BENCHMARK(reactive_tick);

void ParseCreate(benchmark::State& state, const std::string& name) {
  const std::string text = ReadTree(name);
  std::size_t nodes = 0;
  for (auto _ : state) {
    // A fresh factory with the leaves registered, as the reference measured.
    bt::NodeFactory factory;
    RegisterBenchLeaves(factory);
    bt::Tree tree = bt::TreeLoader(factory).LoadText(text, {}, name);
    nodes += tree.nodes().size();
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  state.counters["nodes"] = static_cast<double>(nodes) / static_cast<double>(state.iterations());
}

// BT.CPP 4.10: 528 us.
void tree200_parse_create(benchmark::State& state) {
  ParseCreate(state, "tree200.xml");
}
BENCHMARK(tree200_parse_create);

// Breakdown of tree200_parse_create: the XML parse alone (tinyxml2 takes 45 us here).
void tree200_xml_parse(benchmark::State& state) {
  const std::string text = ReadTree("tree200.xml");
  for (auto _ : state) {
    bt::XmlDocument document = bt::XmlDocument::Parse(text, "tree200.xml");
    benchmark::DoNotOptimize(&document.root());
  }
}
BENCHMARK(tree200_xml_parse);

// Breakdown of tree200_parse_create: a fresh factory with the leaves registered.
void factory_create(benchmark::State& state) {
  for (auto _ : state) {
    bt::NodeFactory factory;
    RegisterBenchLeaves(factory);
    benchmark::DoNotOptimize(factory.Find("SuccessAction"));
  }
}
BENCHMARK(factory_create);

// BT.CPP 4.10: 52 us.
void tree200_tick(benchmark::State& state) {
  bt::Tree tree = Load("tree200.xml");
  TickLoop(state, tree);
}
BENCHMARK(tree200_tick);

// BT.CPP 4.10: 365 us.
void tree200_subtree_parse_create(benchmark::State& state) {
  ParseCreate(state, "tree200_subtree.xml");
}
BENCHMARK(tree200_subtree_parse_create);

// BT.CPP 4.10: 61 us.
void tree200_subtree_tick(benchmark::State& state) {
  bt::Tree tree = Load("tree200_subtree.xml");
  TickLoop(state, tree);
}
BENCHMARK(tree200_subtree_tick);

// BT.CPP 4.10: 1008 ns.
void ports_tick(benchmark::State& state) {
  bt::Tree tree = Load("ports_tick.xml");
  TickLoop(state, tree);
}
BENCHMARK(ports_tick);

// For reference: the same Sequence of two leaves without ports.
void ports_baseline_tick(benchmark::State& state) {
  bt::Tree tree = Load("ports_baseline.xml");
  TickLoop(state, tree);
}
BENCHMARK(ports_baseline_tick);

// BT.CPP 4.10: 95 ns per read.
void get_int(benchmark::State& state) {
  bt::Tree tree = Load("bb_get_int.xml");
  tree.root_blackboard().Set("x", 7);
  PerOperationLoop(state, tree);
}
BENCHMARK(get_int);

// BT.CPP 4.10: 115 ns per write.
void set_int(benchmark::State& state) {
  bt::Tree tree = Load("bb_set_int.xml");
  PerOperationLoop(state, tree);
}
BENCHMARK(set_int);

// BT.CPP 4.10: 88 ns per read.
void get_vec3(benchmark::State& state) {
  bt::Tree tree = Load("bb_get_vec3.xml");
  tree.root_blackboard().Set("p", Vec3{1.0, 2.0, 3.0});
  PerOperationLoop(state, tree);
}
BENCHMARK(get_vec3);

// BT.CPP 4.10: 150 ns per write.
void set_vec3(benchmark::State& state) {
  bt::Tree tree = Load("bb_set_vec3.xml");
  PerOperationLoop(state, tree);
}
BENCHMARK(set_vec3);

// BT.CPP 4.10: 84 ns per read.
void get_int_literal(benchmark::State& state) {
  bt::Tree tree = Load("bb_get_literal.xml");
  PerOperationLoop(state, tree);
}
BENCHMARK(get_int_literal);

}  // namespace
}  // namespace talon::bench
