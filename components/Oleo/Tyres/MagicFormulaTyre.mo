within Oleo.Tyres;
model MagicFormulaTyre
  "Magic Formula 5.2/6.1 tyre in pure lateral slip with first-order relaxation: F_y = D_y sin(C_y atan(B_y alpha_y - E_y (B_y alpha_y - atan(B_y alpha_y)))) + S_Vy, M_z = -t F_y + M_zr"
  import SI = Oleo.Units;
  extends Oleo.Tyres.Interfaces.PartialCasterTyre(
    kappa = -0.15*a^2*K_y,
    alpha(start = alpha_0, fixed = true));

  parameter SI.Force F_z(min = 0) = 9000 "Vertical tyre force (> 0)";
  parameter Oleo.Tyres.Data.MagicFormulaLateral coefficients
    "Magic Formula coefficients (defaults: the Magic Formula counterpart of Somieski's tyre)";
  parameter SI.Angle alpha_0 = 0 "Initial slip angle";

  // Load-dependent factors (constant: F_z is a parameter)
  final parameter Real dfz = (F_z - coefficients.F_z0)/coefficients.F_z0 "Normalised load change";
  final parameter Real C_y = coefficients.pCy1 "Shape factor of F_y";
  final parameter Real mu_y = coefficients.pDy1 + coefficients.pDy2*dfz "Lateral friction coefficient";
  final parameter SI.Force D_y = mu_y*F_z "Peak factor of F_y";
  final parameter Real K_y(unit = "N/rad") = coefficients.pKy1*coefficients.F_z0*sin(coefficients.pKy4*atan(F_z/(coefficients.pKy2*coefficients.F_z0)))
    "Cornering stiffness, dF_y/dalpha at alpha_y = 0";
  final parameter Real B_y(unit = "1/rad") = K_y/(C_y*D_y) "Stiffness factor of F_y";
  final parameter Real E_y0 = coefficients.pEy1 + coefficients.pEy2*dfz "Curvature factor of F_y, symmetric part";
  final parameter SI.Angle S_Hy = coefficients.pHy1 + coefficients.pHy2*dfz "Horizontal shift of F_y";
  final parameter SI.Force S_Vy = F_z*(coefficients.pVy1 + coefficients.pVy2*dfz) "Vertical shift of F_y";
  final parameter Real B_t(unit = "1/rad") = coefficients.qBz1 + coefficients.qBz2*dfz + coefficients.qBz3*dfz^2 "Stiffness factor of the trail";
  final parameter Real C_t = coefficients.qCz1 "Shape factor of the trail";
  final parameter SI.Length D_t = F_z*coefficients.R0/coefficients.F_z0*(coefficients.qDz1 + coefficients.qDz2*dfz) "Peak factor of the trail (trail at alpha_t = 0)";
  final parameter Real E_t0 = coefficients.qEz1 + coefficients.qEz2*dfz + coefficients.qEz3*dfz^2 "Curvature factor of the trail, symmetric part";
  final parameter SI.Angle S_Ht = coefficients.qHz1 + coefficients.qHz2*dfz "Horizontal shift of the trail";
  final parameter Real B_r(unit = "1/rad") = coefficients.qBz9 + coefficients.qBz10*B_y*C_y "Stiffness factor of the residual moment";
  final parameter SI.Torque D_r = F_z*coefficients.R0*(coefficients.qDz6 + coefficients.qDz7*dfz) "Peak residual moment";
  final parameter SI.Angle S_Hf = S_Hy + S_Vy/K_y "Horizontal shift of the residual moment";

  SI.Angle alpha_y "Shifted slip angle of F_y, alpha + S_Hy";
  Real E_y "Curvature factor of F_y";
  SI.Angle alpha_t "Shifted slip angle of the trail, alpha + S_Ht";
  Real E_t "Curvature factor of the trail";
  SI.Length t "Pneumatic trail";
  SI.Angle alpha_r "Shifted slip angle of the residual moment, alpha + S_Hf";
  SI.Torque M_zr "Residual aligning moment";

  SI.Angle alpha_s "Relaxed slip against the undisturbed ground track (alpha without the lateral shift)";
equation
  assert(F_z > 0 and D_y > 0, "Oleo.Tyres.MagicFormulaTyre: needs F_z > 0 and a positive peak factor D_y = mu_y F_z");
  // First-order relaxation of the slip angle (relaxation length sigma)
  // Relaxation against the ground track; a lateral shift of the track adds y_shift/sigma
  // to the slip (y_shift = 0 unless use_lateral_shift, see Interfaces.PartialCasterTyre)
  alpha = alpha_s + y_shift/sigma;
  sigma/V*der(alpha_s) + alpha = alpha_kin;
  // Lateral force
  alpha_y = alpha + S_Hy;
  E_y = E_y0*(1 - coefficients.pEy3*noEvent(sign(alpha_y)));
  F_y = D_y*sin(C_y*atan(B_y*alpha_y - E_y*(B_y*alpha_y - atan(B_y*alpha_y)))) + S_Vy;
  // Aligning moment: pneumatic trail times side force plus residual moment
  alpha_t = alpha + S_Ht;
  E_t = E_t0*(1 + coefficients.qEz4*2/Modelica.Constants.pi*atan(B_t*C_t*alpha_t));
  t = D_t*cos(C_t*atan(B_t*alpha_t - E_t*(B_t*alpha_t - atan(B_t*alpha_t))));
  alpha_r = alpha + S_Hf;
  M_zr = D_r*cos(atan(B_r*alpha_r));
  M_z = -t*F_y + M_zr;
  assert(E_y <= 1 and E_t <= 1, "Oleo.Tyres.MagicFormulaTyre: the curvature factors E_y and E_t must not exceed 1");

  annotation(Documentation(info = "<html>
<p>Pure lateral slip Magic Formula (Pacejka, <i>Tyre and Vehicle Dynamics</i>, sec. 4.3.2:
MF 5.2 in the 2nd ed. 2006, MF 6.1 in the 3rd ed. 2012) with the relaxation of
<code>Interfaces.PartialCasterTyre</code>. Coefficients: the record
<code>coefficients</code> (<code>Data.MagicFormulaLateral</code>), set by modifiers, e.g.
<code>MagicFormulaTyre tyre(coefficients(pDy1 = 1.0, pKy1 = 20))</code>. Units SI, angles in
rad; dfz = (F_z - F_z0)/F_z0.</p>
<pre>
  sigma/V der(alpha) + alpha = alpha_kin,   alpha_kin = psi + (e - a) der(psi)/V

  Side force
  alpha_y = alpha + S_Hy,           S_Hy = pHy1 + pHy2 dfz
  C_y = pCy1
  D_y = mu_y F_z,                   mu_y = pDy1 + pDy2 dfz
  K_y = pKy1 F_z0 sin(pKy4 atan(F_z/(pKy2 F_z0)))
  B_y = K_y/(C_y D_y)
  E_y = (pEy1 + pEy2 dfz)(1 - pEy3 sign(alpha_y))
  S_Vy = F_z (pVy1 + pVy2 dfz)
  F_y = D_y sin(C_y atan(B_y alpha_y - E_y (B_y alpha_y - atan(B_y alpha_y)))) + S_Vy

  Aligning moment
  alpha_t = alpha + S_Ht,           S_Ht = qHz1 + qHz2 dfz
  B_t = qBz1 + qBz2 dfz + qBz3 dfz^2
  C_t = qCz1
  D_t = F_z (R0/F_z0)(qDz1 + qDz2 dfz)
  E_t = (qEz1 + qEz2 dfz + qEz3 dfz^2)(1 + qEz4 (2/pi) atan(B_t C_t alpha_t))
  t   = D_t cos(C_t atan(B_t alpha_t - E_t (B_t alpha_t - atan(B_t alpha_t))))
  alpha_r = alpha + S_Hf,           S_Hf = S_Hy + S_Vy/K_y
  B_r = qBz9 + qBz10 B_y C_y,       C_r = 1
  D_r = F_z R0 (qDz6 + qDz7 dfz)
  M_zr = D_r cos(C_r atan(B_r alpha_r))
  M_z = -t F_y + M_zr

  M_pivot = M_z - e F_y + (kappa/V) der(psi),   flange_a.tau = -M_pivot
  kappa = -0.15 a^2 K_y   (default: Somieski's tread-width moment constant)
</pre>
<p><b>Terms kept and dropped.</b> These are the MF 5.2/6.1 pure-slip equations with camber
gamma = 0 (all gamma terms: pDy3, pEy4, pEy5, pKy3, pKy5, pHy3, pVy3, pVy4, qBz4-6, qDz3-4,
qDz8-11, qEz5, qHz3-4 and the camber stiffness drop out), nominal inflation pressure (MF 6.1's
pressure terms ppx, ppy, ppz drop out), no turn slip (all zeta factors 1), all scaling
factors lambda = 1, V_cx &gt; 0 (sign factors 1), and without the small epsilon that MF adds
to C_y D_y (D_y &gt; 0 is asserted instead). K_y is MF 6.1's form; pKy4 = 2 gives MF 5.2's
pKy1 F_z0 sin(2 atan(F_z/(pKy2 F_z0))). Two simplifications: alpha is the slip angle's
tangent used directly as the slip (the thesis's small-angle alpha = y/sigma; MF's alpha* =
tan(alpha) is the same quantity), and the factor cos'(alpha) = cos(alpha) that MF applies to
the trail t and the residual moment M_zr is left out (it is 1 - alpha^2/2 + ..., below 0.5 %
for |alpha| &lt; 0.1 rad). The limits E_y &lt;= 1 and E_t &lt;= 1 are asserted, not clipped.
Relaxation: one relaxation length sigma for F_y and M_z (MF 5.2 .tir files give it as
sigma_alpha = PTY1 R0 sin(2 atan(F_z/(PTY2 F_z0)))).</p>
<p><b>Signs.</b> See <code>Interfaces.PartialCasterTyre</code>: with pKy1 &gt; 0 F_y has the
sign of alpha and M_z = -t F_y opposes it for |alpha| below the trail's zero. For small
slip F_y = K_y alpha and M_z = -D_t K_y alpha.</p>
<p><b>Smoothness.</b> Everything is analytic except sign(alpha_y) in the pEy3 term, wrapped
in noEvent: F_y stays twice continuously differentiable at alpha_y = 0 because E_y multiplies
B alpha_y - atan(B alpha_y) = O(alpha_y^3). No event, no regularisation needed.</p>
<p>Start: alpha(0) = alpha_0 (fixed).</p>
</html>"));
end MagicFormulaTyre;
