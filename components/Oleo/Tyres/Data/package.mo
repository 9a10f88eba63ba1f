within Oleo.Tyres;
package Data "Parameter records of the tyres"
  record MagicFormulaLateral
    "Magic Formula 5.2/6.1 pure lateral slip coefficients for F_y and M_z (zero camber, nominal inflation pressure, scaling factors 1); defaults matched to Somieski's tyre (Table 2.1) at small slip"
    import SI = Oleo.Units;

    // Nominal values (.tir names FNOMIN, UNLOADED_RADIUS)
    parameter SI.Force F_z0(min = 0) = 9000 "Nominal (rated) vertical load F'_z0 (FNOMIN)";
    parameter SI.Length R0(min = 0) = 0.5 "Unloaded tyre radius (UNLOADED_RADIUS); scales the trail D_t and the residual moment D_r";

    // Lateral force, pure side slip
    parameter Real pCy1 = 1.3 "Shape factor C_y";
    parameter Real pDy1 = 1.7453292519943295 "Friction coefficient mu_y at the nominal load (peak factor D_y = mu_y F_z)";
    parameter Real pDy2 = 0 "Variation of mu_y with load (per unit dfz)";
    parameter Real pEy1 = -1 "Curvature factor E_y at the nominal load (E_y <= 1)";
    parameter Real pEy2 = 0 "Variation of E_y with load (per unit dfz)";
    parameter Real pEy3 = 0 "Asymmetry of E_y: E_y (1 - pEy3 sign(alpha_y))";
    parameter Real pKy1(unit = "1/rad") = 25 "Maximum cornering stiffness K_y / F'_z0";
    parameter Real pKy2 = 2 "Load at which K_y peaks, per F'_z0";
    parameter Real pKy4 = 2 "Curvature of K_y against load (MF 6.1; 2 gives the MF 5.2 form)";
    parameter Real pHy1(unit = "rad") = 0 "Horizontal shift S_Hy at the nominal load";
    parameter Real pHy2(unit = "rad") = 0 "Variation of S_Hy with load (per unit dfz)";
    parameter Real pVy1 = 0 "Vertical shift S_Vy/F_z at the nominal load";
    parameter Real pVy2 = 0 "Variation of S_Vy/F_z with load (per unit dfz)";

    // Aligning moment, pure side slip: pneumatic trail and residual moment
    parameter Real qBz1(unit = "1/rad") = 10 "Trail slope factor B_t at the nominal load";
    parameter Real qBz2(unit = "1/rad") = 0 "Variation of B_t with load (per unit dfz)";
    parameter Real qBz3(unit = "1/rad") = 0 "Variation of B_t with load squared (per unit dfz^2)";
    parameter Real qBz9(unit = "1/rad") = 0 "Slope factor B_r of the residual moment";
    parameter Real qBz10 = 0 "Slope factor of the residual moment, per B_y C_y";
    parameter Real qCz1 = 1.5 "Shape factor C_t of the trail";
    parameter Real qDz1 = 0.2 "Peak trail D_t / (R0 F_z/F'_z0) at the nominal load";
    parameter Real qDz2 = 0 "Variation of the peak trail with load (per unit dfz)";
    parameter Real qDz6 = 0 "Peak residual moment D_r / (F_z R0) at the nominal load";
    parameter Real qDz7 = 0 "Variation of the peak residual moment with load (per unit dfz)";
    parameter Real qEz1 = 0 "Trail curvature E_t at the nominal load (E_t <= 1)";
    parameter Real qEz2 = 0 "Variation of E_t with load (per unit dfz)";
    parameter Real qEz3 = 0 "Variation of E_t with load squared (per unit dfz^2)";
    parameter Real qEz4 = 0 "Variation of E_t with slip: E_t (1 + qEz4 (2/pi) atan(B_t C_t alpha_t))";
    parameter Real qHz1(unit = "rad") = 0 "Trail horizontal shift S_Ht at the nominal load";
    parameter Real qHz2(unit = "rad") = 0 "Variation of S_Ht with load (per unit dfz)";

    annotation(Documentation(info = "<html>
<p>Coefficients of the pure-lateral-slip Magic Formula (Pacejka, <i>Tyre and Vehicle
Dynamics</i>, 2nd ed. 2006 sec. 4.3.2 = MF 5.2; 3rd ed. 2012 sec. 4.3.2 = MF 6.1), names as
in MF-Tyre .tir files (lower-case first letter), for zero camber, nominal inflation pressure,
no turn slip and all scaling factors lambda = 1. Used by <code>Oleo.Tyres.MagicFormulaTyre</code>,
whose documentation gives the equations. Units: F_z0 in N, R0 in m; pKy1 and the B-type
coefficients in 1/rad; the shifts pHy, qHz in rad; all others dimensionless.</p>
<p><b>Sign convention.</b> Pacejka's book convention in which F_y has the sign of alpha
(pKy1 &gt; 0) and M_z = -t F_y opposes it, as in Somieski's model. MF-Tyre .tir files written
in ISO-W axes have PKY1 &lt; 0 (F_y opposite to alpha); for a symmetric tyre (all shifts and
qDz6, qDz7 zero) use pKy1 = -PKY1 and the remaining coefficients unchanged.</p>
<p><b>Defaults</b>: a Magic Formula counterpart of Somieski's nose-gear tyre (thesis Table
2.1: F_z = 9000 N, c_Falpha = 20 1/rad, c_Malpha = -2 m/rad, zeta = 5 deg, alpha_g = 10 deg),
matched where Table 2.1 gives numbers and typical Magic Formula shape factors elsewhere:</p>
<ul>
<li>cornering stiffness at F_z = F_z0: K_y = pKy1 F_z0 sin(2 atan(1/pKy2)) = 25 x 9000 x 0.8
= 180 000 N/rad = c_Falpha F_z (pKy2 = 2 is a typical value; pKy1 follows from it);</li>
<li>peak side force D_y = pDy1 F_z = c_Falpha zeta F_z = 15 708 N (Somieski's saturation
level, pDy1 = 20 x 5 pi/180);</li>
<li>shape factor pCy1 = 1.3 (Pacejka's typical value for the side force) and curvature
pEy1 = -1 (a typical .tir value): the force peaks at about 12 deg and is 0.81 D_y at
zeta;</li>
<li>trail at zero slip D_t = R0 qDz1 = 0.1 m = -c_Malpha / c_Falpha, so the aligning
stiffness is -D_t K_y = c_Malpha F_z = -18 000 N.m/rad (R0 = 0.5 m is assumed: Table 2.1
gives no radius, and only the product R0 qDz1 enters at F_z = F_z0);</li>
<li>trail shape qCz1 = 1.5 and qBz1 = 10 1/rad with E_t = 0: the trail, and with it M_z,
passes through zero at alpha = tan(pi/3)/10 = 9.92 deg, close to Somieski's alpha_g = 10 deg
(beyond it M_z reverses sign, as measured aligning moments do);</li>
<li>no shifts, no residual moment, no load dependence (a symmetric tyre at its nominal
load).</li>
</ul>
<p>With these defaults the small-slip behaviour (and so the linearised shimmy model) equals
Somieski's.</p>
</html>"));
  end MagicFormulaLateral;
end Data;
