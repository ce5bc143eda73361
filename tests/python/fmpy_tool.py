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
"""

import json
import sys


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
        return float(text)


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
    stop, step, inp, start, record = 5.0, 1e-3, None, {}, None
    i = 0
    while i < len(args):
        a = args[i]
        if a == '--stop':
            stop = float(args[i + 1]); i += 2
        elif a == '--step':
            step = float(args[i + 1]); i += 2
        elif a == '--input':
            inp = read_csv_table(args[i + 1]); i += 2
        elif a == '--start':
            k, v = args[i + 1].split('=', 1)
            start[k] = parse_value(v); i += 2
        elif a == '--record':
            record = args[i + 1].split(','); i += 2
        else:
            raise SystemExit(f'unknown option {a}')
    result = simulate_fmu(fmu, fmi_type='CoSimulation', stop_time=stop, output_interval=step,
                          input=inp, start_values=start, output=record)
    write_result(result, out)
    print(json.dumps({'rows': len(result), 'columns': list(result.dtype.names)}))


def rss_kib():
    with open('/proc/self/status') as f:
        for line in f:
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    return -1


def cmd_cycles(fmu, n):
    from fmpy import read_model_description, extract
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
    else:
        raise SystemExit(f'unknown command {cmd}\n{__doc__}')


if __name__ == '__main__':
    main(sys.argv)
