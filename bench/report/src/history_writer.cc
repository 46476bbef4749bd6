#include <cstdio>

#include "hgv/realtime/atomic_file.h"
#include "hgv/report/report.h"

namespace hgv::bench {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

void PutVector(std::FILE* f, const Eigen::Vector3d& v, double scale) {
  std::fprintf(f, ",%.9g,%.9g,%.9g", v[0] * scale, v[1] * scale, v[2] * scale);
}

}  // namespace

void WriteHistoryCsv(const RunResult& result, const std::string& path) {
  realtime::AtomicFile f(path);
  std::fputs(
      "t_s,mu_deg,alpha_deg,beta_deg,mu_ref_deg,alpha_ref_deg,beta_ref_deg,"
      "mu_meas_deg,alpha_meas_deg,beta_meas_deg,p_degps,q_degps,r_degps,"
      "cmd_aileron_deg,cmd_elevator_deg,cmd_rudder_deg,"
      "defl_aileron_deg,defl_elevator_deg,defl_rudder_deg,"
      "delta1_hat_mu,delta1_hat_alpha,delta1_hat_beta,delta1_true_mu,delta1_true_alpha,"
      "delta1_true_beta,delta3_hat_mu,delta3_hat_alpha,delta3_hat_beta,delta3_true_mu,"
      "delta3_true_alpha,delta3_true_beta,S_mu,S_alpha,S_beta,"
      "gain_aileron,gain_elevator,gain_rudder,bias_aileron_deg,bias_elevator_deg,bias_rudder_deg,"
      "altitude_m,V_mps,mach,dynamic_pressure_Pa\n",
      f.file());
  for (const HistorySample& s : result.history) {
    std::fprintf(f.file(), "%.6f", s.t_s);
    PutVector(f.file(), s.x1_true, kRadToDeg);
    PutVector(f.file(), s.x1_ref, kRadToDeg);
    PutVector(f.file(), s.x1_measured, kRadToDeg);
    PutVector(f.file(), s.body_rates_radps, kRadToDeg);
    PutVector(f.file(), s.command_rad, kRadToDeg);
    PutVector(f.file(), s.deflection_rad, kRadToDeg);
    // Delta_1 in rad/s and Delta_3 in rad/s^2, as the observer estimates them.
    PutVector(f.file(), s.delta1_hat, 1.0);
    PutVector(f.file(), s.delta1_true, 1.0);
    PutVector(f.file(), s.delta3_hat, 1.0);
    PutVector(f.file(), s.delta3_true, 1.0);
    PutVector(f.file(), s.sliding_S, 1.0);
    std::fprintf(f.file(), ",%.6g,%.6g,%.6g", s.fault_gain[0], s.fault_gain[1], s.fault_gain[2]);
    std::fprintf(f.file(), ",%.6g,%.6g,%.6g", s.fault_bias_rad[0] * kRadToDeg,
                 s.fault_bias_rad[1] * kRadToDeg, s.fault_bias_rad[2] * kRadToDeg);
    std::fprintf(f.file(), ",%.3f,%.4f,%.5f,%.2f\n", s.altitude_m, s.V_mps, s.mach,
                 s.dynamic_pressure_Pa);
  }
  f.Commit();
}

void WriteMonteCarloCsv(const MonteCarloSummary& mc, const std::string& path) {
  realtime::AtomicFile f(path);
  std::fputs(
      "run,noise_seed,Cl_factor,Cm_factor,Cn_factor,Ixx_factor,Iyy_factor,Izz_factor,mass_factor,"
      "proposed_mu_deg,proposed_alpha_deg,proposed_beta_deg,baseline_mu_deg,baseline_alpha_deg,"
      "baseline_beta_deg,proposed_diverged,baseline_diverged\n",
      f.file());
  int i = 0;
  for (const MonteCarloRun& r : mc.runs) {
    const auto& u = r.uncertainty;
    std::fprintf(f.file(), "%d,%llu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", i++,
                 static_cast<unsigned long long>(r.noise_seed), u.Cl_factor, u.Cm_factor,
                 u.Cn_factor, u.Ixx_factor, u.Iyy_factor, u.Izz_factor, u.mass_factor);
    for (double s : r.proposed.sigma_deg) std::fprintf(f.file(), ",%.6f", s);
    for (double s : r.baseline.sigma_deg) std::fprintf(f.file(), ",%.6f", s);
    std::fprintf(f.file(), ",%d,%d\n", r.proposed.diverged ? 1 : 0, r.baseline.diverged ? 1 : 0);
  }
  f.Commit();
}

}  // namespace hgv::bench
