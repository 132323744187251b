<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="crash" guid="{8958f7ec-b627-5cb9-73f1-92058563ad8c}" description="The whole crash system (controller, vehicle and occupant FMUs in resources/, wired by their SSD) as one FMU, co-simulated inside by crashsim's algorithm at communication_step, with the study's initial-speed search" author="crash co-simulation FMUs project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2cs 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="crash" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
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
    <ScalarVariable name="communication_step" valueReference="0" description="Communication step of the inner co-simulation (crashsim's algorithm), whatever step the outer master takes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="search_initial_speed" valueReference="1" description="At fmi2ExitInitializationMode, find vehicle.v0 and vehicle.barrier_distance as the study does: the car meets the barrier at impact_speed after precrash_time of control (they then read back the resolved values)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="impact_speed" valueReference="2" description="Speed at first contact with the barrier, for search_initial_speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.1" max="100" start="15.277777777777777"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="precrash_time" valueReference="3" description="Time of control before the impact, for search_initial_speed (a whole number of communication steps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="1.5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="controller.brake_torque_front" valueReference="4" description="Brake torque demanded at the front axle (&gt;= 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="controller.brake_torque_rear" valueReference="5" description="Brake torque demanded at the rear axle (&gt;= 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="controller.suspension_force_front" valueReference="6" description="Active suspension force demanded at the front axle, positive up on the body" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="controller.suspension_force_rear" valueReference="7" description="Active suspension force demanded at the rear axle, positive up on the body" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="controller.brake_applied_front" valueReference="8" description="ABS relay state of the front axle (true = brake applied)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="controller.brake_applied_rear" valueReference="9" description="ABS relay state of the rear axle (true = brake applied)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="controller.slip_estimate_front" valueReference="10" description="Front slip the controller computed at the latest sample" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="controller.slip_estimate_rear" valueReference="11" description="Rear slip the controller computed at the latest sample" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="vehicle.x" valueReference="12" description="CG longitudinal position since t = 0 (forward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="vehicle.v" valueReference="13" description="CG longitudinal velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="vehicle.a" valueReference="14" description="CG longitudinal acceleration (negative when decelerating)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vehicle.z" valueReference="15" description="CG heave from static equilibrium (up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="vehicle.z_dot" valueReference="16" description="Heave velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vehicle.z_ddot" valueReference="17" description="Heave acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vehicle.theta" valueReference="18" description="Pitch angle (nose-down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vehicle.theta_dot" valueReference="19" description="Pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vehicle.theta_ddot" valueReference="20" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="vehicle.omega_front" valueReference="21" description="Front axle spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="vehicle.omega_rear" valueReference="22" description="Rear axle spin rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="vehicle.slip_front" valueReference="23" description="Front tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vehicle.slip_rear" valueReference="24" description="Rear tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vehicle.tyre_load_front" valueReference="25" description="Front axle tyre load (&gt;= 0; 0 when the wheels are off the road)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vehicle.tyre_load_rear" valueReference="26" description="Rear axle tyre load (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vehicle.brake_force_front" valueReference="27" description="Front tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="vehicle.brake_force_rear" valueReference="28" description="Rear tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vehicle.rail_deflection_upper" valueReference="29" description="Upper rail deflection, eq (9a) (0 before contact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="vehicle.rail_deflection_lower" valueReference="30" description="Lower rail deflection, eq (9b) corrected (0 before contact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vehicle.rail_force_upper" valueReference="31" description="Upper rail force, pushing the car back" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vehicle.rail_force_lower" valueReference="32" description="Lower rail force, pushing the car back" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vehicle.rail_tip_travel_upper" valueReference="33" description="Travel of the upper rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vehicle.rail_tip_travel_lower" valueReference="34" description="Travel of the lower rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="vehicle.crush" valueReference="35" description="CG travel since first contact (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="vehicle.suspension_travel_front" valueReference="36" description="Front suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="vehicle.suspension_travel_rear" valueReference="37" description="Rear suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="vehicle.in_contact" valueReference="38" description="A rail is in contact with the barrier" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="vehicle.wheel_lifted_front" valueReference="39" description="The front wheels are off the road" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vehicle.wheel_lifted_rear" valueReference="40" description="The rear wheels are off the road" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vehicle.energy_kinetic" valueReference="41" description="Kinetic energy: body translation and pitch, wheel spin" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vehicle.energy_potential" valueReference="42" description="Suspension spring and gravity potential energy, relative to static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vehicle.energy_damper" valueReference="43" description="Energy dissipated in the suspension dampers since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="vehicle.energy_brake" valueReference="44" description="Energy dissipated in the brakes since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vehicle.energy_tyre_slip" valueReference="45" description="Energy dissipated by tyre slip since t = 0 (includes energy_tyre_moment)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vehicle.energy_tyre_moment" valueReference="46" description="Part of energy_tyre_slip: work of the tyre forces' pitch moment (road-level arm z + h, eq 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vehicle.energy_rail" valueReference="47" description="Energy absorbed by the rails since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vehicle.energy_actuator" valueReference="48" description="Work done by the active suspension on the system since t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vehicle.energy_initial" valueReference="49" description="Total energy at t = 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="vehicle.energy_residual" valueReference="50" description="Balance residual (kinetic + potential + damper + brake + tyre slip + rail - actuator - initial) / initial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="occupant.x1" valueReference="51" description="Lower-body absolute longitudinal position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="occupant.x1_dot" valueReference="52" description="Lower-body velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="occupant.x1_ddot" valueReference="53" description="Lower-body acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="occupant.theta2" valueReference="54" description="Middle-body angle from the vertical (forward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="occupant.theta2_dot" valueReference="55" description="Middle-body angular rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="occupant.theta2_ddot" valueReference="56" description="Middle-body angular acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="occupant.theta3" valueReference="57" description="Upper-body (head and neck) angle from the vertical (forward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="occupant.theta3_dot" valueReference="58" description="Upper-body angular rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="occupant.theta3_ddot" valueReference="59" description="Upper-body angular acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="occupant.neck_angle" valueReference="60" description="Relative angle theta3 - theta2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="occupant.neck_angle_ddot" valueReference="61" description="Relative angular acceleration theta3'' - theta2''" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="occupant.lower_body_displacement" valueReference="62" description="Lower-body displacement relative to the vehicle, x1 - x (the lower belt stretch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="occupant.upper_belt_stretch" valueReference="63" description="Upper belt stretch (eq 22b)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="occupant.head_displacement" valueReference="64" description="Forward travel of the upper-body CG relative to the vehicle CG translation since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="occupant.belt_force_lower" valueReference="65" description="Lower belt spring + damper force, positive when restraining" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="occupant.belt_force_upper" valueReference="66" description="Upper belt spring + damper force, positive when restraining" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="occupant.head_acceleration" valueReference="67" description="Resultant absolute acceleration of the upper-body CG (vehicle heave included, gravity not)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="occupant.chest_acceleration" valueReference="68" description="Resultant absolute acceleration of the middle-body CG (vehicle heave included, gravity not)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="occupant.energy_kinetic" valueReference="69" description="Occupant kinetic energy E (eq 20, corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="occupant.energy_potential" valueReference="70" description="Occupant potential energy V (eq 21, heave included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="occupant.energy_dissipated" valueReference="71" description="Energy dissipated in the belt dampers since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="occupant.neck_moment" valueReference="72" description="Neck moment: the pivot-2 spring moment k_r23 (theta3 - theta2), flexion (head forward) positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="occupant.neck_axial_force" valueReference="73" description="Axial force of the neck on the head-neck mass at pivot 2, tension positive (gravity included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="occupant.neck_shear_force" valueReference="74" description="Shear force of the neck on the head-neck mass at pivot 2, perpendicular to its axis, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="controller.case" valueReference="75" description="Study case of Table 1: 1 free rolling, 2 ABS, 3 ABS + AS, 4 ABS + anti-pitch, 5 ABS + under-pitch (paper, Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="5" start="2"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="controller.slip_release" valueReference="76" description="Slip at which the ABS releases the brake (paper text: 0.3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.3"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="controller.slip_apply" valueReference="77" description="Slip at which the ABS re-applies the brake (paper text: 0.18); must be below slip_release" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.18"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="controller.brake_torque_max_front" valueReference="78" description="Front axle brake torque when applied (project default: enough to lock the wheels, so the ABS cycles)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="3000"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="controller.brake_torque_max_rear" valueReference="79" description="Rear axle brake torque when applied (project default: enough to lock the wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="1500"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="controller.wheel_radius" valueReference="80" description="Wheel rolling radius used for the slip (project default; must match the vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2" start="0.3"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="controller.slip_velocity_floor" valueReference="81" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default, keeps the slip finite at standstill)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="10" start="0.5"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="controller.suspension_force" valueReference="82" description="Active suspension force per axle (paper text: 2000 N per wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="2000"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="controller.anti_pitch_band" valueReference="83" description="Anti-pitch (case 4): u_front = -u_rear = suspension_force * clip(theta / anti_pitch_band, -1, 1) (project default 0.25 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="1e-6" max="1" start="0.004363323129985824"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="controller.sample_period" valueReference="84" description="Controller sample period; outputs change only at sample instants (project default: the default communication step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="10" start="0.001"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="vehicle.v0" valueReference="85" description="Initial forward speed; the wheels start rolling without slip (scenario parameter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100" max="100" start="15"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="vehicle.barrier_distance" valueReference="86" description="Gap at t = 0 between the rail tips and the barrier; large = barrier far away (scenario parameter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000000" start="1000"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="vehicle.mass" valueReference="87" description="Body mass m (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1" max="100000" start="1200"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="vehicle.pitch_inertia" valueReference="88" description="Pitch moment of inertia I_yy about the CG (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1" max="1000000" start="1490"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="vehicle.k_susp_front" valueReference="89" description="Front suspension stiffness k_Sf (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="100000000" start="36500"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="vehicle.k_susp_rear" valueReference="90" description="Rear suspension stiffness k_Sr (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="100000000" start="27500"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="vehicle.c_susp_front" valueReference="91" description="Front suspension damping c_f (paper); &gt; 0, it also sets how a lifted wheel drops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.001" max="10000000" start="2200"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="vehicle.c_susp_rear" valueReference="92" description="Rear suspension damping c_r (paper); &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.001" max="10000000" start="1800"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="vehicle.l_front" valueReference="93" description="CG to front axle l_f; the rail tips are as far ahead (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="1.185"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="vehicle.l_rear" valueReference="94" description="CG to rear axle l_r (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10" start="1.58"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="vehicle.cg_height" valueReference="95" description="CG height above the road h (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="5" start="0.452"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="vehicle.e_upper" valueReference="96" description="Upper rail height above the CG e_1 (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.15"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="vehicle.e_lower" valueReference="97" description="Lower rail depth below the CG e_2 (project default: a load path below the CG pitches the car nose-down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.25"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="vehicle.upper_rail_stages" valueReference="98" description="Upper rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="vehicle.upper_rail_stiffness_1" valueReference="99" description="Upper rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="2100000"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="vehicle.upper_rail_stiffness_2" valueReference="100" description="Upper rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="35500"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="vehicle.upper_rail_stiffness_3" valueReference="101" description="Upper rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="120000"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="vehicle.upper_rail_stiffness_4" valueReference="102" description="Upper rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="900000"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="vehicle.upper_rail_stiffness_5" valueReference="103" description="Upper rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="vehicle.upper_rail_stiffness_6" valueReference="104" description="Upper rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="vehicle.upper_rail_stage_end_1" valueReference="105" description="Upper rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="vehicle.upper_rail_stage_end_2" valueReference="106" description="Upper rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.35"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="vehicle.upper_rail_stage_end_3" valueReference="107" description="Upper rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.6"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="vehicle.upper_rail_stage_end_4" valueReference="108" description="Upper rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="vehicle.upper_rail_stage_end_5" valueReference="109" description="Upper rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="vehicle.lower_rail_stages" valueReference="110" description="Lower rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="vehicle.lower_rail_stiffness_1" valueReference="111" description="Lower rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="3400000"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="vehicle.lower_rail_stiffness_2" valueReference="112" description="Lower rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="61300"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="vehicle.lower_rail_stiffness_3" valueReference="113" description="Lower rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="200000"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="vehicle.lower_rail_stiffness_4" valueReference="114" description="Lower rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="1500000"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="vehicle.lower_rail_stiffness_5" valueReference="115" description="Lower rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="vehicle.lower_rail_stiffness_6" valueReference="116" description="Lower rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="vehicle.lower_rail_stage_end_1" valueReference="117" description="Lower rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.04"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="vehicle.lower_rail_stage_end_2" valueReference="118" description="Lower rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.35"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="vehicle.lower_rail_stage_end_3" valueReference="119" description="Lower rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.6"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="vehicle.lower_rail_stage_end_4" valueReference="120" description="Lower rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="vehicle.lower_rail_stage_end_5" valueReference="121" description="Lower rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="vehicle.rail_restitution" valueReference="122" description="Deflection over which an unloading rail's force falls to 0 before it is deactivated for good (project default; paper: small restitution, plastic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="vehicle.front_tyre_barrier_travel" valueReference="123" description="CG travel after first contact at which the front wheels reach the barrier; while the travel is at least this the front tyres carry no longitudinal force (project default; paper text)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="vehicle.wheel_radius" valueReference="124" description="Wheel rolling radius r_w (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="2" start="0.3"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="vehicle.wheel_inertia_front" valueReference="125" description="Front axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="vehicle.wheel_inertia_rear" valueReference="126" description="Rear axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.001" max="1000" start="2"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="vehicle.mu_peak" valueReference="127" description="Peak friction coefficient mu_0 of eq (3b) (project default; 0 switches the tyre forces off)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="3" start="0.9"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="vehicle.slip_peak" valueReference="128" description="Slip lambda_0 at which mu peaks, eq (3b) (project default, inside the ABS window)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="0.2"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="vehicle.slip_velocity_floor" valueReference="129" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="10" start="0.5"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="vehicle.actuator_stroke" valueReference="130" description="Active suspension stroke from static in the direction of the force (paper text: 100 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1" start="0.1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="vehicle.actuator_fade" valueReference="131" description="Travel over which the active force fades to 0 before the stroke end (project default); &lt;= actuator_stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="1" start="0.005"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="vehicle.gravity" valueReference="132" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="vehicle.internal_step" valueReference="133" description="Internal central-difference step; each fmi2DoStep is sub-stepped, the last sub-step shortened (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.0001" start="1e-5"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="occupant.m1" valueReference="134" description="Lower-body mass, legs and pelvis (paper, secondary impact data)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="500" start="26.68"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="occupant.m2" valueReference="135" description="Middle-body mass, abdomen, thorax, arms (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="500" start="46.06"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="occupant.m3" valueReference="136" description="Upper-body mass, neck and head (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="100" start="5.52"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="occupant.k_r12" valueReference="137" description="Rotational stiffness of pivot 1, acts on theta2 - theta (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000" start="280"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="occupant.k_r23" valueReference="138" description="Rotational stiffness of pivot 2, acts on theta3 - theta2 (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000" start="200"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="occupant.l1" valueReference="139" description="Vehicle CG to lower-body CG (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="3" start="0.3"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="occupant.l2" valueReference="140" description="Middle-body length, CG at mid-length (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="2" start="0.427"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="occupant.l3" valueReference="141" description="Upper-body length, CG at mid-length (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="2" start="0.24"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="occupant.l4" valueReference="142" description="Lever arm of the upper belt on the middle body, eq 22b (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="2" start="0.3"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="occupant.l5" valueReference="143" description="Vehicle CG to the upper belt anchor (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="3" start="0.35"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="occupant.beta" valueReference="144" description="Angle from the vertical to the line vehicle CG - lower-body CG (project default 60 deg: lower body 0.26 m behind, 0.15 m above the CG)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="occupant.gamma" valueReference="145" description="Angle from the vertical to the line vehicle CG - upper belt anchor (project default 30 deg: anchor 0.30 m above, 0.175 m behind the CG)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="occupant.belt_stiffness_total" valueReference="146" description="Total seat-belt stiffness, lower + upper (paper: 98.1 kN/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="100000000" start="98100"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="occupant.belt_upper_share" valueReference="147" description="Share of stiffness and damping in the upper belt (paper: upper:lower = 2:3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.4"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="occupant.belt_damping_ratio" valueReference="148" description="Belt damping ratio: c_total = 2 ratio sqrt(k_total (m1+m2+m3)) (paper: 20 %, read as a damping ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="occupant.slack_lower" valueReference="149" description="Lower belt slack (paper: zero)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="occupant.slack_upper" valueReference="150" description="Upper belt slack (paper: zero)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="occupant.cg_height" valueReference="151" description="Vehicle CG height above the road; only the level of V (paper: 0.452 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="5" start="0.452"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="occupant.gravity" valueReference="152" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="occupant.internal_step" valueReference="153" description="Internal central-difference step; must also satisfy internal_step * omega_max &lt;= 1 (project default 1e-4 s: the study's peaks move by &lt; 0.001 % from 1e-5 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="0.01" start="0.0001"/>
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
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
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
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
