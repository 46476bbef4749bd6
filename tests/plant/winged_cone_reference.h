#pragma once
// Second implementation of the NOTES.md winged-cone fits for the tests: each fit is transcribed as
// a table of monomials c * a^i * M^j * d^k (so (aM)^2 is {c, 2, 2, 0}, (a M^2)^2 is {c, 2, 4, 0}),
// a different representation from the library's expanded polynomials. No clamping: callers stay
// inside the fits' validity.

#include <cmath>
#include <vector>

namespace hgv::plant::testing {

struct Monomial {
  double c;
  int a, M, d;
};
using Fit = std::vector<Monomial>;

inline double Eval(const Fit& fit, double a, double M, double d = 0.0) {
  double sum = 0.0;
  for (const Monomial& t : fit) sum += t.c * std::pow(a, t.a) * std::pow(M, t.M) * std::pow(d, t.d);
  return sum;
}

// clang-format off
inline const Fit kCLa = {{-8.19E-02,0,0,0},{4.70E-02,0,1,0},{1.86E-02,1,0,0},{-4.73E-04,1,1,0},
  {-9.19E-03,0,2,0},{-1.52E-04,2,0,0},{5.99E-07,2,2,0},{7.74E-04,0,3,0},{4.08E-06,3,0,0},
  {-2.93E-05,0,4,0},{-3.91E-07,4,0,0},{4.12E-07,0,5,0},{1.30E-08,5,0,0}};
inline const Fit kCLe = {{-1.45E-05,0,0,0},{1.01E-04,1,0,0},{7.10E-06,0,1,0},{-4.14E-04,0,0,1},
  {-3.51E-06,1,0,1},{4.70E-06,1,1,0},{8.72E-06,0,1,1},{-1.70E-07,1,1,1}};
inline const Fit kCDa = {{8.717E-02,0,0,0},{-3.307E-02,0,1,0},{3.179E-03,1,0,0},{-1.250E-04,1,1,0},
  {5.036E-03,0,2,0},{-1.100E-03,2,0,0},{1.405E-07,2,2,0},{-3.658E-04,0,3,0},{3.175E-04,3,0,0},
  {1.274E-05,0,4,0},{-2.985E-05,4,0,0},{-1.705E-07,0,5,0},{9.766E-07,5,0,0}};
inline const Fit kCDe = {{4.5548E-04,0,0,0},{2.5411E-05,1,0,0},{-1.1436E-04,0,1,0},
  {3.2187E-06,2,0,0},{3.0140E-06,0,2,0},{-3.6417E-05,0,0,1},{-5.3015E-07,1,1,1},
  {6.9629E-06,0,0,2},{2.1026E-12,2,2,2}};
inline const Fit kCDr = {{7.50E-04,0,0,0},{-2.29E-05,1,0,0},{-9.69E-05,0,1,0},{8.76E-07,2,0,0},
  {2.70E-06,0,2,0},{-1.83E-06,0,0,1},{9.13E-09,1,1,1},{1.97E-06,0,0,2},{-1.77E-11,2,2,2}};
inline const Fit kCYb = {{-2.9253E-01,0,1,0},{2.8803E-03,1,0,0},{-2.8943E-04,1,1,0},
  {5.4822E-02,0,2,0},{7.3535E-04,2,0,0},{-4.6490E-09,2,4,0},{-2.0675E-08,4,2,0},
  {4.6205E-06,2,2,0},{2.6144E-11,4,4,0},{-4.3203E-03,0,3,0},{-3.7405E-04,3,0,0},
  {1.5495E-04,0,4,0},{2.8183E-05,4,0,0},{-2.0829E-06,0,5,0},{-5.2083E-07,5,0,0}};
inline const Fit kCYr = {{3.84E-04,0,0,1},{-1.17E-05,1,0,1},{-1.07E-05,0,1,1},{2.60E-07,1,1,1}};
inline const Fit kClb = {{-1.402E-01,0,0,0},{3.326E-02,0,1,0},{-7.590E-04,1,0,0},
  {8.596E-06,1,1,0},{-3.794E-03,0,2,0},{2.354E-06,2,0,0},{-1.044E-08,2,2,0},{2.219E-04,0,3,0},
  {-6.462E-06,0,4,0},{7.419E-08,0,5,0}};
inline const Fit kClda = {{2 * 1.170E-04,0,0,0},{2 * 2.794E-08,1,1,0}};
inline const Fit kClp = {{-2.99E-01,0,0,0},{7.47E-02,0,1,0},{1.38E-03,1,0,0},{-8.78E-05,1,1,0},
  {-9.13E-03,0,2,0},{-2.04E-04,2,0,0},{-1.52E-07,2,2,0},{5.73E-04,0,3,0},{-3.86E-05,3,0,0},
  {-1.79E-05,0,4,0},{4.21E-06,4,0,0},{2.20E-07,0,5,0},{-1.15E-07,5,0,0}};
inline const Fit kCma = {{-2.192E-02,0,0,0},{7.739E-03,0,1,0},{-2.260E-03,1,0,0},
  {1.808E-04,1,1,0},{-8.849E-04,0,2,0},{2.616E-04,2,0,0},{-2.880E-07,2,2,0},{4.617E-05,0,3,0},
  {-7.887E-05,3,0,0},{-1.143E-06,0,4,0},{8.288E-06,4,0,0},{1.082E-08,0,5,0},{-2.789E-07,5,0,0}};
inline const Fit kCme = {{-5.67E-05,0,0,0},{-6.59E-05,1,0,0},{-1.51E-06,0,1,0},{2.89E-04,0,0,1},
  {4.48E-06,1,0,1},{-4.46E-06,1,1,0},{-5.87E-06,0,1,1},{9.72E-08,1,1,1}};
inline const Fit kCmq = {{-1.36,0,0,0},{3.86E-01,0,1,0},{7.85E-04,1,0,0},{1.40E-04,1,1,0},
  {-5.42E-02,0,2,0},{2.36E-03,2,0,0},{-1.95E-06,2,2,0},{3.80E-03,0,3,0},{-1.48E-03,3,0,0},
  {-1.30E-04,0,4,0},{1.69E-04,4,0,0},{1.71E-06,0,5,0},{-5.93E-06,5,0,0}};
inline const Fit kCnb = {{6.998E-04,1,0,0},{5.9115E-02,0,1,0},{-7.525E-05,1,1,0},
  {2.516E-04,2,0,0},{-1.4824E-02,0,2,0},{-2.1924E-07,2,2,0},{-1.0777E-04,3,0,0},
  {1.2692E-03,0,3,0},{1.0707E-08,3,3,0},{9.4989E-06,4,0,0},{-4.7098E-05,0,4,0},
  {-5.5472E-11,4,4,0},{-2.5953E-07,5,0,0},{6.4284E-07,0,5,0},{8.5863E-14,5,5,0}};
inline const Fit kCnrudder = {{-5.28E-04,0,0,1},{1.39E-05,1,0,1},{1.65E-05,0,1,1},
  {-3.13E-07,1,1,1}};
inline const Fit kCnr = {{-2.41,0,0,0},{5.96E-01,0,1,0},{-2.74E-03,1,0,0},{2.09E-04,1,1,0},
  {-7.57E-02,0,2,0},{1.15E-03,2,0,0},{-6.53E-08,2,2,0},{4.90E-03,0,3,0},{-3.87E-04,3,0,0},
  {-1.57E-04,0,4,0},{3.60E-05,4,0,0},{1.96E-06,0,5,0},{-1.18E-06,5,0,0}};
// clang-format on

struct RefCoefficients {
  double CL, CD, CY, Cl, Cm, Cn;
};

// Structure (5) as NOTES.md maps it; angles of the fits in degrees, beta and rates in rad(/s).
inline RefCoefficients RefWingedCone(double M, double a_deg, double beta_rad, double p, double q,
                                     double r, double V, double b, double c, double da_deg,
                                     double de_deg, double dr_deg) {
  const double a = a_deg;
  const double re = de_deg + da_deg;
  const double le = de_deg - da_deg;
  RefCoefficients k{};
  k.CL = Eval(kCLa, a, M) + Eval(kCLe, a, M, re) + Eval(kCLe, a, M, le);
  k.CD = Eval(kCDa, a, M) + Eval(kCDe, a, M, re) + Eval(kCDe, a, M, le) + Eval(kCDr, a, M, dr_deg);
  k.CY = Eval(kCYb, a, M) * beta_rad + Eval(kCYr, a, M, dr_deg);
  k.Cl =
      Eval(kClb, a, M) * beta_rad + Eval(kClda, a, M) * da_deg + Eval(kClp, a, M) * p * b / (2 * V);
  k.Cm = Eval(kCma, a, M) + Eval(kCme, a, M, re) + Eval(kCme, a, M, le) +
         Eval(kCmq, a, M) * q * c / (2 * V);
  k.Cn = Eval(kCnb, a, M) * beta_rad + Eval(kCnrudder, a, M, dr_deg) +
         Eval(kCnr, a, M) * r * b / (2 * V);
  return k;
}

}  // namespace hgv::plant::testing
