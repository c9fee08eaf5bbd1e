bcf_network: 1
name: flagship
description: >
  The blast-to-crew chain: a buried mine under a vehicle, from the explosive to two occupants'
  spines. 0.75 kg of C-4 buried 50 mm deep in soil (Tillotson EOS, the paper's soil set)
  detonates under a circular belly plate (radius 0.5 m, 0.45 m above the ground).
  mpmice.IceStepping solves the explosive products, soil and air with the multi-material ICE
  method on a 2D axisymmetric grid (10 mm cells) to 5 ms, handing snapshots of the fields to a
  ParaView writer as it goes and recording the plate's segment pressures. rom.VehicleMotion turns
  them into the force on the plate and moves a 4 t vehicle as one rigid body off the ground, on to
  40 ms: after the 5 ms record the blast force is taken as zero and the vehicle flies under
  gravity (its summary bounds the impulse left out by the force at 5 ms times 35 ms, a loose bound:
  that force is decaying). The same load curves drive the belly plate as a deforming
  structure: fe.Explicit on examples/fe/belly_plate_disc.k (Belytschko-Tsay shells on the disc's
  mid-surface, mild steel), each shell taking the curve of the fan triangle above and below it
  (footprint mapping), its rim clamped to the hull: a ring of rigid shells (*MAT_RIGID, x, z
  and rotations held) shares the rim nodes and follows the vehicle's vertical velocity
  (base_motion on the rim, the y axis). The plate is damped relative to the hull
  (*DAMPING_RELATIVE: 5 % of critical at the flat plate's first mode, 204 Hz; the ratio
  Newmark & Hall recommend for welded steel near yield, as quoted by Chopra, Dynamics of
  Structures, table 11.2.1), so its ringing about the hull dies out
  while the hull's flight is not slowed. The plate runs to 40 ms too, its loads dropping to zero
  after the record (loads_after_record: zero). The centre, a seat mount at r = 0.25 m and a rim
  node are recorded (CSV, PNG, the final plate for ParaView). Two seats, one injury report: a
  seat on the hull wall takes the vehicle's acceleration (occupant.DRI 'DRI hull seat'), a seat
  on the floor plate the seat mount's vertical acceleration ('DRI floor seat');
  occupant.CombineReports joins them and the report is written with a plot against the 17.7
  limit. 40 ms covers both spines' peaks (the hull seat's at ~25 ms, the floor seat's at
  ~11 ms), so the DRIs come from complete records: about 4.4 for the hull seat (1.2 m/s at 5 ms,
  less gravity's share by the peak) and 6.6 for the floor seat, whose spine is compressed by the
  plate's permanent set at the mount (about 17 mm, within ~2 ms: faster than the spine can
  follow) on top of the hull's motion. Both DRIs keep the default free-response tail: the
  damped plate's ringing about the hull has fallen from ~5 m/s after the blast to ~0.7 m/s at
  40 ms (e^{-c t/2}), so the mount's last velocity (1.0 m/s against the hull's 0.9) is the
  seat's motion to that much (docs/user-guide.md, the flagship). Scoping assumptions, each
  the place of a later stage: the plate does not feed back into the blast (the ICE sees a rigid
  plate), the vehicle's mass moves as one rigid body under the blast force on that rigid plate,
  the plate's structural damping is one ratio at one frequency, the seats have no dynamics of their own, soil is a fluid
  without strength (Soil-and-Foam on the MPM side: the MPM stage), products from a
  constant-volume detonation of the whole charge. About 30 s on one core (26 s measured, 21 Dec).
nodes:
  - name: plate
    component: bcf.GeometrySource
    parameters:
      file: ../ice/plate_disc.stl
      length_unit: m
      require_closed: true
    position: [80, 200]
  - name: ice
    component: mpmice.IceStepping
    parameters:
      setup: ../ice/buried_charge.setup.yaml
      cfl: 0.4
      gauge_interval: 5 us
      field_times: [0.25 ms, 0.5 ms, 0.75 ms, 1 ms, 2 ms, 3 ms, 4 ms]
    position: [320, 200]
  - name: paraview
    component: bcf.VtkWriter
    parameters: {basename: buried_charge}
    position: [560, 60]
  - name: blast_tables
    component: bcf.CsvWriter
    parameters: {basename: buried_charge}
    position: [560, 340]
  - name: plate_loads
    component: bcf.CsvWriter
    parameters: {basename: plate_loads}
    position: [560, 200]
  - name: vehicle
    component: rom.VehicleMotion
    parameters:
      vehicle_mass: 4000 kg
      vertical_axis: y
      end_time: 40 ms
    position: [800, 200]
  - name: motion_table
    component: bcf.CsvWriter
    parameters: {basename: vehicle_motion}
    position: [1040, 340]
  - name: dri
    component: occupant.DRI
    parameters:
      channel: acceleration
      measure: DRI hull seat
    position: [1040, 200]
  - name: floor_dri
    component: occupant.DRI
    parameters:
      channel: seat mount.acceleration_y
      measure: DRI floor seat
    position: [1280, 480]
  - name: crew
    component: occupant.CombineReports
    position: [1280, 200]
  - name: injury
    component: occupant.InjuryReportWriter
    parameters: {basename: injury_report}
    position: [1520, 200]
  - name: belly_deck
    component: fe.KeywordReader
    parameters:
      file: ../fe/belly_plate_disc.k
      units: kg-m-s
    position: [560, 480]
  - name: belly
    component: fe.Explicit
    parameters:
      end_time: 40 ms
      loads_after_record: zero
      mapping: footprint
      footprint_distance: 11 mm
      history: centre, seat mount, 242   # node 242: on the rim
      history_interval: 5 us
      threads: 1
      base_nodes: rim
      base_channel: velocity
      base_direction: y
    position: [800, 480]
  - name: belly_tables
    component: bcf.CsvWriter
    parameters: {basename: belly_plate}
    position: [1040, 480]
  - name: belly_plot
    component: bcf.PlotWriter
    parameters:
      basename: belly_plate
      title: Belly plate (fe, clamped rim) - vertical displacement
      channels: centre.displacement_y, seat mount.displacement_y
    position: [1040, 600]
  - name: belly_paraview
    component: bcf.VtkWriter
    parameters: {basename: belly_plate}
    position: [1040, 720]
connections:
  - {from: plate.surface, to: ice.structure}
  - {from: plate.surface, to: paraview.surface}
  - {from: ice.fields, to: paraview.field}
  - {from: ice.gauges, to: blast_tables.series}
  - {from: ice.summary, to: blast_tables.table}
  - {from: ice.loads, to: plate_loads.curves}
  - {from: plate.surface, to: vehicle.surface}
  - {from: ice.loads, to: vehicle.loads}
  - {from: vehicle.motion, to: motion_table.series}
  - {from: vehicle.summary, to: motion_table.table}
  - {from: vehicle.motion, to: dri.seat_acceleration}
  - {from: vehicle.motion, to: belly.base_motion}
  - {from: belly.histories, to: floor_dri.seat_acceleration}
  - {from: dri.report, to: crew.first}
  - {from: floor_dri.report, to: crew.second}
  - {from: crew.report, to: injury.report}
  - {from: dri.response, to: injury.histories}
  - {from: floor_dri.response, to: injury.more_histories}
  - {from: plate.surface, to: belly.surface}
  - {from: ice.loads, to: belly.loads}
  - {from: belly_deck.model, to: belly.model}
  - {from: belly.histories, to: belly_tables.series}
  - {from: belly.summary, to: belly_tables.table}
  - {from: belly.histories, to: belly_plot.series}
  - {from: belly.state, to: belly_paraview.fe_model}
coupling:
  - {name: blast, nodes: [ice], end_time: 5 ms, observers: [paraview]}
