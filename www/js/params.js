// Readable names of the model parameters that can be scaled (sensitivity,
// comparison): the dimensional derivative and the coefficient it comes from.
const LABELS = {
  "roll.beta": "l_\u03b2 (Cl_\u03b2, dihedral effect)",
  "roll.p": "l_p (Cl_p, roll damping)",
  "roll.q": "l_q",
  "roll.r": "l_r (Cl_r)",
  "roll.da": "l_\u03b4a (Cl_\u03b4a, aileron power)",
  "roll.dr": "l_\u03b4r (Cl_\u03b4r)",
  "pitch.constant": "m0 (Cm at zero rates)",
  "pitch.alpha": "m_\u03b1 (Cm_\u03b1)",
  "pitch.q": "m_q (Cm_q, pitch damping)",
  "pitch.alphadot": "m_\u03b1\u0307 (Cm_\u03b1dot)",
  "pitch.de": "m_\u03b4e (Cm_\u03b4e, elevator power)",
  "yaw.beta": "n_\u03b2 (Cn_\u03b2, weathercock stability)",
  "yaw.p": "n_p (Cn_p)",
  "yaw.q": "n_q",
  "yaw.r": "n_r (Cn_r, yaw damping)",
  "yaw.da": "n_\u03b4a (Cn_\u03b4a, adverse yaw)",
  "yaw.dr": "n_\u03b4r (Cn_\u03b4r, rudder power)",
  "alpha.constant": "z0 (lift at zero elevator)",
  "alpha.alpha": "z_\u03b1 (lift slope)",
  "alpha.de": "z_\u03b4e",
  "beta.beta": "y_\u03b2 (CY_\u03b2)",
  "beta.p": "y_p",
  "beta.r": "y_r",
  "beta.da": "y_\u03b4a",
  "beta.dr": "y_\u03b4r",
  jx: "Jx = (Iz \u2212 Iy)/Ix",
  jy: "Jy = (Iz \u2212 Ix)/Iy",
  jz: "Jz = (Iy \u2212 Ix)/Iz",
  g_over_v: "g/V",
};

export function paramLabel(name) {
  return LABELS[name] ?? name;
}
