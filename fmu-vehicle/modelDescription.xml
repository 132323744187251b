<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="vehicle" guid="{0cb5d99c-b07b-1db6-b96e-e66957bc722c}" description="3-DOF vehicle dynamics-crash plant: body x, z, pitch; wheel spin with Coulomb brakes; active suspension; upper and lower plastic front-end rails; rigid barrier" author="crash co-simulation FMUs project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2cs 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="vehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: calls that went through but deserve attention"/>
    <Category name="logStatusError" description="Errors: refused calls and model failures, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable (for example after a panic)"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose; off unless loggingOn)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="brake_torque_front" valueReference="0" description="Brake torque at the front axle (magnitude; negative values act as 0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="brake_torque_rear" valueReference="1" description="Brake torque at the rear axle (magnitude; negative values act as 0)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="suspension_force_front" valueReference="2" description="Active suspension force demand at the front axle, positive up on the body; the plant enforces the actuator stroke limit" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="suspension_force_rear" valueReference="3" description="Active suspension force demand at the rear axle, positive up on the body; the plant enforces the actuator stroke limit" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="x" valueReference="4" description="CG longitudinal position since t = 0 (forward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="v" valueReference="5" description="CG longitudinal velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="a" valueReference="6" description="CG longitudinal acceleration (negative when decelerating)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="z" valueReference="7" description="CG heave from static equilibrium (up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="z_dot" valueReference="8" description="Heave velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="z_ddot" valueReference="9" description="Heave acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="theta" valueReference="10" description="Pitch angle (nose-down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="theta_dot" valueReference="11" description="Pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="theta_ddot" valueReference="12" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="omega_front" valueReference="13" description="Front axle spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="omega_rear" valueReference="14" description="Rear axle spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="slip_front" valueReference="15" description="Front tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="slip_rear" valueReference="16" description="Rear tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="tyre_load_front" valueReference="17" description="Front axle tyre load (&gt;= 0; 0 when the wheels are off the road)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="tyre_load_rear" valueReference="18" description="Rear axle tyre load (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="brake_force_front" valueReference="19" description="Front tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="brake_force_rear" valueReference="20" description="Rear tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="rail_deflection_upper" valueReference="21" description="Upper rail deflection, eq (9a) (0 before contact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="rail_deflection_lower" valueReference="22" description="Lower rail deflection, eq (9b) corrected (0 before contact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="rail_force_upper" valueReference="23" description="Upper rail force, pushing the car back" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rail_force_lower" valueReference="24" description="Lower rail force, pushing the car back" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rail_tip_travel_upper" valueReference="25" description="Travel of the upper rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rail_tip_travel_lower" valueReference="26" description="Travel of the lower rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="crush" valueReference="27" description="CG travel since first contact (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="suspension_travel_front" valueReference="28" description="Front suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="suspension_travel_rear" valueReference="29" description="Rear suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="in_contact" valueReference="30" description="A rail is in contact with the barrier" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="wheel_lifted_front" valueReference="31" description="The front wheels are off the road" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="wheel_lifted_rear" valueReference="32" description="The rear wheels are off the road" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="energy_kinetic" valueReference="33" description="Kinetic energy: body translation and pitch, wheel spin" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="energy_potential" valueReference="34" description="Suspension spring and gravity potential energy, relative to static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="energy_damper" valueReference="35" description="Energy dissipated in the suspension dampers since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="energy_brake" valueReference="36" description="Energy dissipated in the brakes since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="energy_tyre_slip" valueReference="37" description="Energy dissipated by tyre slip since t = 0 (includes energy_tyre_moment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="energy_tyre_moment" valueReference="38" description="Part of energy_tyre_slip: work of the tyre forces' pitch moment (road-level arm z + h, eq 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="energy_rail" valueReference="39" description="Energy absorbed by the rails since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="energy_actuator" valueReference="40" description="Work done by the active suspension on the system since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="energy_initial" valueReference="41" description="Total energy at t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="energy_residual" valueReference="42" description="Balance residual (kinetic + potential + damper + brake + tyre slip + rail - actuator - initial) / initial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="v0" valueReference="43" description="Initial forward speed; the wheels start rolling without slip (scenario parameter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100" max="100" start="15"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="barrier_distance" valueReference="44" description="Gap at t = 0 between the rail tips and the barrier; large = barrier far away (scenario parameter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000000" start="1000"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="mass" valueReference="45" description="Body mass m (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="100000" start="1200"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="pitch_inertia" valueReference="46" description="Pitch moment of inertia I_yy about the CG (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1" max="1000000" start="1490"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="k_susp_front" valueReference="47" description="Front suspension stiffness k_Sf (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="100000000" start="36500"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="k_susp_rear" valueReference="48" description="Rear suspension stiffness k_Sr (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="100000000" start="27500"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="c_susp_front" valueReference="49" description="Front suspension damping c_f (paper); &gt; 0, it also sets how a lifted wheel drops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.001" max="10000000" start="2200"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="c_susp_rear" valueReference="50" description="Rear suspension damping c_r (paper); &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.001" max="10000000" start="1800"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="l_front" valueReference="51" description="CG to front axle l_f; the rail tips are as far ahead (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="1.185"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="l_rear" valueReference="52" description="CG to rear axle l_r (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="1.58"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="cg_height" valueReference="53" description="CG height above the road h (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="5" start="0.452"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="e_upper" valueReference="54" description="Upper rail height above the CG e_1 (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.15"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="e_lower" valueReference="55" description="Lower rail depth below the CG e_2 (project default: a load path below the CG pitches the car nose-down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.25"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="upper_rail_stages" valueReference="56" description="Upper rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="upper_rail_stiffness_1" valueReference="57" description="Upper rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="2100000"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="upper_rail_stiffness_2" valueReference="58" description="Upper rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="35500"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="upper_rail_stiffness_3" valueReference="59" description="Upper rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="120000"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="upper_rail_stiffness_4" valueReference="60" description="Upper rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="900000"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="upper_rail_stiffness_5" valueReference="61" description="Upper rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="upper_rail_stiffness_6" valueReference="62" description="Upper rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="upper_rail_stage_end_1" valueReference="63" description="Upper rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="upper_rail_stage_end_2" valueReference="64" description="Upper rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.35"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="upper_rail_stage_end_3" valueReference="65" description="Upper rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.6"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="upper_rail_stage_end_4" valueReference="66" description="Upper rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="upper_rail_stage_end_5" valueReference="67" description="Upper rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="lower_rail_stages" valueReference="68" description="Lower rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="lower_rail_stiffness_1" valueReference="69" description="Lower rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="3400000"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="lower_rail_stiffness_2" valueReference="70" description="Lower rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="61300"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="lower_rail_stiffness_3" valueReference="71" description="Lower rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="200000"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="lower_rail_stiffness_4" valueReference="72" description="Lower rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="1500000"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="lower_rail_stiffness_5" valueReference="73" description="Lower rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="lower_rail_stiffness_6" valueReference="74" description="Lower rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="lower_rail_stage_end_1" valueReference="75" description="Lower rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="lower_rail_stage_end_2" valueReference="76" description="Lower rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.35"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="lower_rail_stage_end_3" valueReference="77" description="Lower rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.6"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="lower_rail_stage_end_4" valueReference="78" description="Lower rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="lower_rail_stage_end_5" valueReference="79" description="Lower rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="rail_restitution" valueReference="80" description="Deflection over which an unloading rail's force falls to 0 before it is deactivated for good (project default; paper: small restitution, plastic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="front_tyre_barrier_travel" valueReference="81" description="CG travel after first contact at which the front wheels reach the barrier; while the travel is at least this the front tyres carry no longitudinal force (project default; paper text)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="wheel_radius" valueReference="82" description="Wheel rolling radius r_w (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2" start="0.3"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheel_inertia_front" valueReference="83" description="Front axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheel_inertia_rear" valueReference="84" description="Rear axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="mu_peak" valueReference="85" description="Peak friction coefficient mu_0 of eq (3b) (project default; 0 switches the tyre forces off)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="3" start="0.9"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="slip_peak" valueReference="86" description="Slip lambda_0 at which mu peaks, eq (3b) (project default, inside the ABS window)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="0.2"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="slip_velocity_floor" valueReference="87" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="10" start="0.5"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="actuator_stroke" valueReference="88" description="Active suspension stroke from static in the direction of the force (paper text: 100 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="actuator_fade" valueReference="89" description="Travel over which the active force fades to 0 before the stroke end (project default); &lt;= actuator_stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="1" start="0.005"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="gravity" valueReference="90" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="internal_step" valueReference="91" description="Internal central-difference step; each fmi2DoStep is sub-stepped, the last sub-step shortened (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.0001" start="1e-5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
