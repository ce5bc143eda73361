"""fmpy side of the cross-checks. The Rust integration tests run this script
(with the pinned fmpy of .venv) and compare what it writes with the bundled
master and with direct Rust runs of the models.

Commands (all print JSON on stdout, or exit non-zero with a message):
  validate FMU
      fmpy.validation.validate_fmu and read_model_description(validate=True)
  simulate FMU OUT.csv [--stop S] [--step H] [--input IN.csv]
                       [--start NAME=VALUE ...] [--record NAME,NAME]
      fmpy.simulate_fmu(fmi_type='CoSimulation', output_interval=H); the
      result is written with full float precision (repr), Booleans as 0/1
  cycles FMU N
      N times: load the library, instantiate, set up, 10 steps, free,
      unload (fmpy's FMU2Slave.freeInstance unloads the library); reports
      the resident set size before and after
  discard FMU
      runs with solver.maxSubSteps so that a step is discarded and reports
      how fmpy's simulate_fmu ends
  readcsv FILE
      fmpy.util.read_csv: the column names, the row count, the first and
      last rows (as repr strings: exact, whatever the JSON reader does)
  ssp SSP STOP STEP OUT.csv
      fmpy.ssp.simulation.simulate_ssp(SSP, stop_time=STOP, step_size=STEP)
      (Jacobi; it ignores parameter bindings, starts every connector at 0,
      labels the outputs of the step [t, t+h] with t); written as `simulate`
  ssp-bound SSP STOP STEP OUT.csv
      as `ssp`, with the SSD's parameter bindings (read by fmpy's own read_ssd) passed to
      simulate_ssp as its parameter_set, named Component.variable, each value converted to its
      type (fmpy's set_value takes a Boolean as `value != 0.0`, so the text "false" would be
      true). fmpy's start convention stays: every connector is 0 for the first step
  container IN.fmu OUT.fmu STEP
      fmpy.container_fmu.cli.create_container_fmu (FMI 2.0 flavour, fmpy's
      prebuilt container_fmu binary) around one Tatra815 component: variable
      0 is the independent `time`, then the six road.<tyre>.z inputs, the
      six tyre.<tyre>.Fz outputs and body.z; fixedInternalStepSize = STEP
  steploop FMU N
      FMU2Slave: N communication steps of 1 ms, each setReal of the six road
      heights, doStep, getReal of ten outputs (six Fz, body.z, body.pitch,
      body.roll, body.az), timed with time.perf_counter: ns per step
  steprun FMU OUT.csv --stop S --step H [--grid] [--start NAME=VALUE ...]
                      [--change T:NAME=VALUE ...] [--record NAME,NAME]
      FMU2Slave driven by this loop, because simulate_fmu cannot set a value mid-run: the
      --start values after instantiation, before fmi2EnterInitializationMode; steps from
      t = k*H to S, and at the first communication point t >= T sets NAME=VALUE (a tunable
      parameter or an input, set in Step mode before that step). Values by the variable's type:
      setReal / setInteger (Integer, Enumeration) / setBoolean (1 or true) / setString. Each
      step is doStep(t, H) (libcosim's and a plain loop's step), with --grid
      doStep(t, (k+1)*H - t) (simulate_fmu's and the bundled master's grid). Writes the recorded
      Real variables at t = 0 and after every step (time = (k+1)*H), full precision (repr)
"""

import atexit
import json
import shutil
import sys

import run_options


def extract(fmu):
    """fmpy.extract, the folder removed when this script exits (fmpy leaves it to the caller)."""
    from fmpy import extract as fmpy_extract
    d = fmpy_extract(fmu)
    atexit.register(shutil.rmtree, d, ignore_errors=True)
    return d


def read_csv_table(path):
    import numpy as np
    with open(path) as f:
        header = f.readline().strip().split(',')
        rows = [tuple(float(x) for x in line.strip().split(',')) for line in f if line.strip()]
    dtype = [(name, np.float64) for name in header]
    return np.array(rows, dtype=dtype)


def write_result(result, path):
    names = result.dtype.names
    with open(path, 'w') as f:
        f.write(','.join(names) + '\n')
        lines = []
        for row in result:
            lines.append(','.join(repr(float(v)) for v in row))
        f.write('\n'.join(lines))


def parse_value(text):
    if text in ('true', 'false'):
        return text == 'true'
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text  # a String variable (e.g. road.file)


def cmd_validate(fmu):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu
    problems = validate_fmu(fmu)
    md = read_model_description(fmu, validate=True)
    print(json.dumps({
        'problems': problems,
        'guid': md.guid,
        'modelIdentifier': md.coSimulation.modelIdentifier,
        'variables': len(md.modelVariables),
        'outputs': len(md.outputs),
        'initialUnknowns': len(md.initialUnknowns),
    }))


def cmd_simulate(fmu, out, args):
    from fmpy import simulate_fmu
    p = run_options.parser('fmpy_tool.py simulate', stop=5.0, step=1e-3)
    p.add_argument('--input', type=read_csv_table, help='an input table (CSV)')
    p.add_argument('--start', type=run_options.name_value, action='append', default=[], help='a start value')
    o = p.parse_args(args)
    start = {k: parse_value(v) for k, v in o.start}
    result = simulate_fmu(fmu, fmi_type='CoSimulation', stop_time=o.stop, output_interval=o.step,
                          input=o.input, start_values=start, output=o.record)
    write_result(result, out)
    print(json.dumps({'rows': len(result), 'columns': list(result.dtype.names)}))


def rss_kib():
    with open('/proc/self/status') as f:
        for line in f:
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    return -1


def cmd_cycles(fmu, n):
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(fmu)
    d = extract(fmu)
    first = None
    for k in range(n):
        s = FMU2Slave(guid=md.guid, unzipDirectory=d,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f'cycle{k}')
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        for j in range(10):
            s.doStep(currentCommunicationPoint=j * 1e-3, communicationStepSize=1e-3)
        s.terminate()
        s.freeInstance()
        if k == 9:
            first = rss_kib()
    print(json.dumps({'cycles': n, 'rss_after_10_kib': first, 'rss_end_kib': rss_kib()}))


def cmd_discard(fmu):
    from fmpy import simulate_fmu
    # 1 ms steps need 2 sub-steps of 0.5 ms; a limit of 1 discards the first step.
    result = simulate_fmu(fmu, fmi_type='CoSimulation', stop_time=0.1, output_interval=1e-3,
                          start_values={'solver.maxSubSteps': 1})
    print(json.dumps({'rows': len(result), 'last_time': float(result['time'][-1])}))


def cmd_readcsv(path):
    from fmpy.util import read_csv
    t = read_csv(path)
    print(json.dumps({'columns': list(t.dtype.names), 'rows': len(t),
                      'first': [repr(float(v)) for v in t[0]], 'last': [repr(float(v)) for v in t[-1]]}))


def cmd_ssp(ssp, stop, step, out):
    from fmpy.ssp.simulation import simulate_ssp
    result = simulate_ssp(ssp, stop_time=float(stop), step_size=float(step))
    write_result(result, out)
    print(json.dumps({'rows': len(result), 'columns': list(result.dtype.names),
                      'first_time': float(result['time'][0]), 'last_time': float(result['time'][-1])}))


def bound_parameter_set(ssp):
    from fmpy.ssp.ssd import read_ssd, find_components, ParameterSet, Parameter
    ssd = read_ssd(ssp)
    convert = {'Real': float, 'Integer': int, 'Enumeration': int,
               'Boolean': lambda v: v in ('true', '1')}
    out = ParameterSet(name='bindings', parameters=[])
    for c in find_components(ssd.system):
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    if p.type not in convert:
                        raise SystemExit('%s.%s: fmpy cannot set a %s parameter' % (c.name, p.name, p.type))
                    out.parameters.append(Parameter(name=c.name + '.' + p.name, type=p.type,
                                                    value=convert[p.type](p.value)))
    return out


def cmd_ssp_bound(ssp, stop, step, out):
    import time
    from fmpy.ssp.simulation import simulate_ssp
    ps = bound_parameter_set(ssp)
    t0 = time.perf_counter()
    result = simulate_ssp(ssp, stop_time=float(stop), step_size=float(step), parameter_set=ps)
    wall = time.perf_counter() - t0
    write_result(result, out)
    print(json.dumps({'rows': len(result), 'columns': list(result.dtype.names), 'parameters': len(ps.parameters),
                      'wall_s': wall}))


TYRES = ['frontRight', 'frontLeft', 'rearRight1', 'rearRight2', 'rearLeft1', 'rearLeft2']


def cmd_container(fmu, out, step):
    import tempfile
    from pathlib import Path
    from fmpy import read_model_description
    from fmpy.model_description import (ModelDescription, CoSimulation, DefaultExperiment,
                                        ModelVariable, Unknown)
    from fmpy.container_fmu.config import Configuration, Component
    from fmpy.container_fmu.cli import create_container_fmu
    step = float(step)
    inner_md = read_model_description(fmu)
    inner = {v.name: v for v in inner_md.modelVariables}
    component = Component(name='tatra', filename=Path(fmu), modelDescription=inner_md)

    def var(name, causality, variability, start=None):
        v = ModelVariable(name=name, type='Real', causality=causality, variability=variability)
        v.start = start
        v.unit = inner[name].unit if name in inner else 's'
        return v

    time = var('time', 'independent', 'continuous')
    inputs = [var(f'road.{t}.z', 'input', 'continuous', '0.0') for t in TYRES]
    outputs = [var(n, 'output', 'continuous') for n in [f'tyre.{t}.Fz' for t in TYRES] + ['body.z']]
    md = ModelDescription(fmiVersion='2.0', modelName='Tatra815Container',
                          instantiationToken='{5a1f6f2e-3c7b-4d59-9d0a-1c2e3f405060}',
                          generationTool='fmpy.container_fmu (wheelroad tests)')
    md.coSimulation = CoSimulation(modelIdentifier='container_fmu', fixedInternalStepSize=step,
                                   canHandleVariableCommunicationStepSize=True)
    md.defaultExperiment = DefaultExperiment(startTime='0.0', stopTime='1.0', stepSize=str(step))
    md.unitDefinitions = inner_md.unitDefinitions
    md.modelVariables = [time] + inputs + outputs
    md.outputs = [Unknown(variable=v) for v in outputs]
    md.initialUnknowns = [Unknown(variable=v) for v in outputs]
    mappings = {}  # the container reserves value reference 0 for time: no mapping
    for v in inputs + outputs:
        mappings[v] = [(component, inner[v.name])]
    config = Configuration(parallelDoStep=False, modelDescription=md, components=[component],
                           connections=[], variableMappings=mappings)
    # create_container_fmu removes and recreates the folder, and renames the
    # zip to OUT: keep the folder on OUT's file system.
    out = str(Path(out).resolve())
    with tempfile.TemporaryDirectory(dir=Path(out).parent) as d:
        (Path(d) / 'unzip').mkdir()
        create_container_fmu(config, Path(d) / 'unzip', Path(out))
    print(json.dumps({'container': out, 'variables': len(md.modelVariables), 'step': step}))


def cmd_steploop(fmu, n):
    import time
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    road = [vr[f'road.{t}.z'] for t in TYRES]
    outs = [vr[f'tyre.{t}.Fz'] for t in TYRES] + [vr[x] for x in ('body.z', 'body.pitch', 'body.roll', 'body.az')]
    d = extract(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName='steploop')
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    import math
    h = 1e-3
    # the road table of benches/master.rs (it repeats every 10000 steps there)
    zs = [[0.01 * math.sin(7.0 * (k % 10000) * h + j) + 0.004 * math.sin(31.0 * (k % 10000) * h + 2.0 * j)
           for j in range(6)] for k in range(n)]
    acc = 0.0
    t0 = time.perf_counter()
    for k in range(n):
        s.setReal(road, zs[k])
        s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        acc += s.getReal(outs)[0]
    t1 = time.perf_counter()
    s.terminate()
    s.freeInstance()
    print(json.dumps({'steps': n, 'ns_per_step': (t1 - t0) * 1e9 / n, 'checksum': acc}))


def cmd_steprun(fmu, out, args):
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave
    p = run_options.with_starts_and_changes(run_options.parser('fmpy_tool.py steprun'))
    p.add_argument('--grid', action='store_true', help='step on the master grid start + k*step')
    o = p.parse_args(args)
    stop, step, grid, starts, changes, record = o.stop, o.step, o.grid, o.start, o.change, o.record
    if stop is None or step is None:
        raise SystemExit('steprun: --stop S and --step H are required')
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    d = extract(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName='steprun')

    def put(name, text):
        if name not in var:
            raise SystemExit(f'no variable {name}')
        v = var[name]
        if v.type == 'Real':
            s.setReal([v.valueReference], [float(text)])
        elif v.type in ('Integer', 'Enumeration'):
            s.setInteger([v.valueReference], [int(text)])
        elif v.type == 'Boolean':
            s.setBoolean([v.valueReference], [text in ('1', 'true')])
        else:
            s.setString([v.valueReference], [text])

    s.instantiate()
    for name, text in starts:
        put(name, text)
    s.setupExperiment(startTime=0.0, stopTime=stop)
    s.enterInitializationMode()
    s.exitInitializationMode()
    vrs = [var[n].valueReference for n in record]
    n = int(round(stop / step))
    pending = sorted(changes)
    rows = [[0.0] + list(s.getReal(vrs))]
    for k in range(n):
        t = k * step
        while pending and pending[0][0] <= t + 1e-12:
            _, (name, text) = pending.pop(0)
            put(name, text)
        # --grid: to the next grid point (k+1)*H, as simulate_fmu and the bundled master's
        # `simulate`; without it the step is H itself, as libcosim and a plain loop over do_step
        h = (k + 1) * step - t if grid else step
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append([(k + 1) * step] + list(s.getReal(vrs)))
    s.terminate()
    s.freeInstance()
    with open(out, 'w') as f:
        f.write(','.join(['time'] + record) + '\n')
        f.write('\n'.join(','.join(repr(float(x)) for x in r) for r in rows))
    print(json.dumps({'steps': n, 'changes': len(changes), 'rows': len(rows)}))


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    cmd = argv[1]
    if cmd == 'validate':
        cmd_validate(argv[2])
    elif cmd == 'simulate':
        cmd_simulate(argv[2], argv[3], argv[4:])
    elif cmd == 'cycles':
        cmd_cycles(argv[2], int(argv[3]))
    elif cmd == 'discard':
        cmd_discard(argv[2])
    elif cmd == 'readcsv':
        cmd_readcsv(argv[2])
    elif cmd == 'ssp':
        cmd_ssp(argv[2], argv[3], argv[4], argv[5])
    elif cmd == 'ssp-bound':
        cmd_ssp_bound(argv[2], argv[3], argv[4], argv[5])
    elif cmd == 'container':
        cmd_container(argv[2], argv[3], argv[4])
    elif cmd == 'steploop':
        cmd_steploop(argv[2], int(argv[3]))
    elif cmd == 'steprun':
        cmd_steprun(argv[2], argv[3], argv[4:])
    else:
        raise SystemExit(f'unknown command {cmd}\n{__doc__}')


if __name__ == '__main__':
    main(sys.argv)
