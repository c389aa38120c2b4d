// A 10,000-point DAVE-ML gridded table (100 x 100, built in memory as a .dml text) evaluated
// by daveml::Model, against the orbiter's own 2-D table CL (models/orbiter/data/aero/CL.csv)
// evaluated by TableND, both at points sweeping the tables the same way; and one F-16 aero
// model evaluation (18 tables, 32 calculations).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "blocks/table_nd.hpp"
#include "daveml/model.hpp"

namespace {

std::string big_table_dml() {
  std::string bx, by, v;
  for (int i = 0; i < 100; ++i) {
    bx += (i ? "," : "") + std::to_string(0.3 * i);        // "mach" 0..29.7
    by += (i ? "," : "") + std::to_string(-10.0 + 0.6 * i);  // "alpha" -10..49.4
  }
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) v += std::to_string(std::sin(0.01 * i * j)) + (i == 99 && j == 99 ? "" : ",");
  return "<DAVEfunc><fileHeader name=\"bench\"/>"
         "<variableDef name=\"mach\" varID=\"mach\" units=\"nd\"><isInput/></variableDef>"
         "<variableDef name=\"alpha\" varID=\"alpha\" units=\"deg\"><isInput/></variableDef>"
         "<variableDef name=\"c\" varID=\"c\" units=\"nd\"><isOutput/></variableDef>"
         "<breakpointDef bpID=\"M\"><bpVals>" + bx + "</bpVals></breakpointDef>"
         "<breakpointDef bpID=\"A\"><bpVals>" + by + "</bpVals></breakpointDef>"
         "<griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"M\"/><bpRef bpID=\"A\"/></breakpointRefs>"
         "<dataTable>" + v + "</dataTable></griddedTableDef>"
         "<function name=\"f\"><independentVarRef varID=\"mach\"/><independentVarRef varID=\"alpha\"/>"
         "<dependentVarRef varID=\"c\"/><functionDefn><griddedTableRef gtID=\"T\"/></functionDefn></function>"
         "</DAVEfunc>";
}

void BM_DaveML_Table_10000(benchmark::State& st) {
  const auto m = arfds::daveml::Model::parse(big_table_dml(), "bench.dml");
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  const auto im = *m.find("mach"), ia = *m.find("alpha"), ic = *m.find("c");
  double p[2] = {1.3, -9.0};
  for (auto _ : st) {
    v[im] = p[0];
    v[ia] = p[1];
    m.evaluate(v.data());
    benchmark::DoNotOptimize(v[ic]);
    p[0] += 0.37;
    if (p[0] > 29.0) p[0] -= 27.7;
    p[1] += 0.77;
    if (p[1] > 49.0) p[1] -= 58.0;
  }
}
BENCHMARK(BM_DaveML_Table_10000);

void BM_Orbiter_TableND_2D_CL(benchmark::State& st) {
  const auto t = arfds::TableND::load_csv(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/aero/CL.csv");
  double p[2] = {1.3, -9.0};
  for (auto _ : st) {
    double y = t.eval(p);
    benchmark::DoNotOptimize(y);
    p[0] += 0.37;
    if (p[0] > 29.0) p[0] -= 27.7;
    p[1] += 0.77;
    if (p[1] > 49.0) p[1] -= 58.0;
  }
}
BENCHMARK(BM_Orbiter_TableND_2D_CL);

// The same 10,000 points in a TableND called directly (the orbiter's interpolator): what
// the DAVE-ML path adds over it.
void BM_TableND_Same_10000(benchmark::State& st) {
  const auto m = arfds::daveml::Model::parse(big_table_dml(), "bench.dml");
  const arfds::TableND& t = *m.tables().front().table;
  double p[2] = {1.3, -9.0};
  for (auto _ : st) {
    double y = t.eval(p);
    benchmark::DoNotOptimize(y);
    p[0] += 0.37;
    if (p[0] > 29.0) p[0] -= 27.7;
    p[1] += 0.77;
    if (p[1] > 49.0) p[1] -= 58.0;
  }
}
BENCHMARK(BM_TableND_Same_10000);

// Flight-like inputs: the condition moves a little each pass (as along a trajectory), for
// the DAVE-ML table and the orbiter's CL table.
void BM_DaveML_Table_10000_Flight(benchmark::State& st) {
  const auto m = arfds::daveml::Model::parse(big_table_dml(), "bench.dml");
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  const auto im = *m.find("mach"), ia = *m.find("alpha"), ic = *m.find("c");
  double p[2] = {1.3, -9.0}, d[2] = {0.0037, 0.0077};
  for (auto _ : st) {
    v[im] = p[0];
    v[ia] = p[1];
    m.evaluate(v.data());
    benchmark::DoNotOptimize(v[ic]);
    p[0] += d[0];
    if (p[0] > 29.0 || p[0] < 0.5) d[0] = -d[0];
    p[1] += d[1];
    if (p[1] > 49.0 || p[1] < -9.5) d[1] = -d[1];
  }
}
BENCHMARK(BM_DaveML_Table_10000_Flight);

void BM_Orbiter_TableND_2D_CL_Flight(benchmark::State& st) {
  const auto t = arfds::TableND::load_csv(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/aero/CL.csv");
  double p[2] = {1.3, -9.0}, d[2] = {0.0037, 0.0077};
  for (auto _ : st) {
    double y = t.eval(p);
    benchmark::DoNotOptimize(y);
    p[0] += d[0];
    if (p[0] > 29.0 || p[0] < 0.5) d[0] = -d[0];
    p[1] += d[1];
    if (p[1] > 49.0 || p[1] < -9.5) d[1] = -d[1];
  }
}
BENCHMARK(BM_Orbiter_TableND_2D_CL_Flight);

void BM_DaveML_F16_Aero(benchmark::State& st) {
  const auto m = arfds::daveml::Model::load("/work/shared/reference/daveml/F16_aero.dml");
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  const auto ia = *m.find("alpha"), ib = *m.find("beta"), iv = *m.find("vt");
  v[iv] = 500;
  double a = -9.0, b = -20.0;
  for (auto _ : st) {
    v[ia] = a;
    v[ib] = b;
    m.evaluate(v.data());
    benchmark::DoNotOptimize(v.data());
    a += 0.77;
    if (a > 44.0) a -= 53.0;
    b += 0.31;
    if (b > 29.0) b -= 49.0;
  }
}
BENCHMARK(BM_DaveML_F16_Aero);

}  // namespace

BENCHMARK_MAIN();
