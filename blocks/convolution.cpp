#include "blocks/convolution.hpp"

#include <cmath>
#include <stdexcept>

namespace arfds::conv {

FirstOrderPQ pq1(double W, double h) {
  if (!std::isfinite(W) || !std::isfinite(h) || h <= 0.0)
    throw std::invalid_argument("first-order convolution: need finite W and step h > 0 (W = " +
                                std::to_string(W) + " 1/s, h = " + std::to_string(h) + " s)");
  FirstOrderPQ c;
  c.W = W;
  c.h = h;
  c.P = std::exp(-W * h);
  if (std::fabs(W * h) >= 0.1) {
    // Listing PQ1 000006-000031.
    const double z = 1.0 / W;
    c.q1 = (1.0 - c.P) * z;
    c.q2 = (h - c.q1) * z;
    c.q3 = (h * h * 0.5 - c.q2) * z;  // HH5 = H*H*.5
  } else {
    // q_i = h^i sum_k (-Wh)^k / (k+i)!, 25 terms: |Wh| < 0.1 converges far below rounding.
    const double a = -W * h;
    double s1 = 0, s2 = 0, s3 = 0;
    double term = 1.0;  // a^k / k!
    for (int k = 0; k < 25; ++k) {
      // a^k/(k+1)! = term/(k+1), a^k/(k+2)! = term/((k+1)(k+2)), ...
      const double t1 = term / (k + 1);
      const double t2 = t1 / (k + 2);
      const double t3 = t2 / (k + 3);
      s1 += t1;
      s2 += t2;
      s3 += t3;
      term *= a / (k + 1);
    }
    c.q1 = h * s1;
    c.q2 = h * h * s2;
    c.q3 = h * h * h * s3;
  }
  return c;
}

Reconstruction parse_reconstruction(const std::string& s) {
  if (s == "a") return Reconstruction::Start;
  if (s == "b") return Reconstruction::End;
  if (s == "c") return Reconstruction::Average;
  throw std::invalid_argument("reconstruction must be a (u(t_k)), b (u(t_k+h)) or c (average), not '" +
                              s + "'");
}

FirstOrderForm parse_first_order_form(const std::string& s) {
  if (s == "1/(s+W)") return FirstOrderForm::Unit;
  if (s == "K/(s+W)") return FirstOrderForm::Gain;
  if (s == "Ks/(s+W)") return FirstOrderForm::GainS;
  if (s == "K(As+B)/(s+W)") return FirstOrderForm::GainLead;
  throw std::invalid_argument("first-order form must be one of 1/(s+W), K/(s+W), Ks/(s+W), "
                              "K(As+B)/(s+W), not '" + s + "'");
}

SecondOrderForm parse_second_order_form(const std::string& s) {
  if (s == "1/(s2+Ds+E)") return SecondOrderForm::Unit;
  if (s == "K/(s2+Ds+E)") return SecondOrderForm::Gain;
  if (s == "Ks/(s2+Ds+E)") return SecondOrderForm::GainS;
  if (s == "Ks2/(s2+Ds+E)") return SecondOrderForm::GainS2;
  if (s == "K(s+A)/(s2+Ds+E)") return SecondOrderForm::GainLead;
  if (s == "K(As2+Bs+C)/(s2+Ds+E)") return SecondOrderForm::GainQuadratic;
  throw std::invalid_argument(
      "second-order form must be one of 1/(s2+Ds+E), K/(s2+Ds+E), Ks/(s2+Ds+E), "
      "Ks2/(s2+Ds+E), K(s+A)/(s2+Ds+E), K(As2+Bs+C)/(s2+Ds+E), not '" + s + "'");
}

SecondOrderPQ pq2(double D, double E, double h) {
  if (!std::isfinite(D) || !std::isfinite(E) || !std::isfinite(h) || h <= 0.0)
    throw std::invalid_argument("second-order convolution: need finite D, E and step h > 0");
  SecondOrderPQ c;
  c.D = D;
  c.E = E;
  c.h = h;
  const double sigma = 0.5 * D;          // roots -sigma +- sqrt(sigma^2 - E)
  const double nu2 = sigma * sigma - E;  // > 0 real unequal, 0 equal, < 0 complex
  c.roots = nu2 > 0 ? RootType::RealUnequal : (nu2 < 0 ? RootType::Complex : RootType::RealEqual);

  double g, gd, S1, S2, S3;
  if (std::fabs(D) * h < 0.25 && std::fabs(E) * h * h < 0.25) {
    // Power series of the impulse response: g = sum g_k t^k/k!, g_0 = 0, g_1 = 1,
    // g_{k+2} = -D g_{k+1} - E g_k. Then g' = sum g_{k+1} t^k/k!, S_i = sum g_k t^{k+i}/(k+i)!.
    double gk = 0.0, gk1 = 1.0;  // g_k, g_{k+1}
    double hk = 1.0;              // h^k/k!
    g = gd = S1 = S2 = S3 = 0.0;
    for (int k = 0; k < 40; ++k) {
      const double h1 = hk * h / (k + 1), h2 = h1 * h / (k + 2), h3 = h2 * h / (k + 3);
      g += gk * hk;
      gd += gk1 * hk;
      S1 += gk * h1;
      S2 += gk * h2;
      S3 += gk * h3;
      const double gk2 = -D * gk1 - E * gk;
      gk = gk1;
      gk1 = gk2;
      hk = h1;
    }
  } else {
    if (E == 0.0)
      throw std::invalid_argument(
          "second-order convolution with E = 0 (a root at s = 0): realise it as an integrator "
          "and a first-order section");
    const double es = std::exp(-sigma * h);
    switch (c.roots) {
      case RootType::Complex: {
        const double w = std::sqrt(-nu2);
        const double sn = std::sin(w * h) / w;
        g = es * sn;
        gd = es * (std::cos(w * h) - sigma * sn);
        break;
      }
      case RootType::RealEqual:
        g = h * es;
        gd = es * (1.0 - sigma * h);
        break;
      case RootType::RealUnequal: {
        const double nu = std::sqrt(nu2);
        if (nu * h > 0.5) {  // well separated: the two exponentials directly
          const double l1 = -sigma + nu, l2 = -sigma - nu;
          const double e1 = std::exp(l1 * h), e2 = std::exp(l2 * h);
          g = (e1 - e2) / (l1 - l2);
          gd = (l1 * e1 - l2 * e2) / (l1 - l2);
        } else {  // nearly equal: sinh form, smooth as nu -> 0
          const double sn = std::sinh(nu * h) / nu;
          g = es * sn;
          gd = es * (std::cosh(nu * h) - sigma * sn);
        }
        break;
      }
    }
    S1 = (1.0 - gd - D * g) / E;
    S2 = (h - g - D * S1) / E;
    S3 = (0.5 * h * h - S1 - D * S2) / E;
  }
  c.p11 = gd + D * g;
  c.p12 = g;
  c.p21 = -E * g;
  c.p22 = gd;
  c.q[0][0] = S1;
  c.q[0][1] = S2;
  c.q[0][2] = S3;
  c.q[1][0] = g;
  c.q[1][1] = S1;
  c.q[1][2] = S2;
  return c;
}

}  // namespace arfds::conv
