# Run a planned salsa sweep on Kubernetes: an Indexed Job, one trial per index.
#
# Kubernetes sets JOB_COMPLETION_INDEX (0 .. completions-1) in every pod, and
# `salsa sweep run` runs that trial. The sweep folder lives on a shared
# ReadWriteMany volume (NFS, CephFS, EFS, Filestore ...) mounted at /sweep in
# every pod; each trial writes /sweep/trials/<id>/ atomically, a finished trial
# is skipped, so a retried index (backoffLimitPerIndex) just redoes its trial.
#
# Workflow:
#   0. The shared folder: kubectl apply -f deploy/k8s/sweep-pvc.yaml
#   1. Plan into the volume, with the scenario files where the pods see them
#      too. The plan records the scenario paths as given, so plan with the
#      paths the pods will use, e.g. with the spec and scenes copied to
#      /sweep/spec/ (a one-off pod that mounts the claim, or a machine that
#      mounts the same share at /sweep):
#        salsa sweep plan /sweep/spec/spec.yaml --out /sweep
#   2. N=$(jq .trial_count plan.json)   # without jq: grep -o '"trial_count": *[0-9]*' plan.json
#      Set `completions: N` below (and `parallelism`: how many pods at once):
#        sed "s/^  completions: .*/  completions: $N/" deploy/k8s/sweep-job.yaml | kubectl apply -f -
#   3. kubectl wait --for=condition=complete --timeout=2h job/salsa-sweep
#      (or condition=failed; `kubectl get job salsa-sweep -o jsonpath='{.status.failedIndexes}'`
#      names the trials that failed every retry)
#   4. Merge, once every index is done, failed ones included:
#        salsa sweep merge /sweep     # trials.csv, summary.json, junit.xml; exit 1 if a gate misses
#      in a pod that mounts the claim: kubectl apply -f deploy/k8s/sweep-merge-job.yaml
#
# The image: any image with the salsa executable on PATH and its runtime
# libraries (MuJoCo, OpenCV, EGL/Mesa: see scripts/install_deps.sh), e.g. built
# FROM debian:12 by running scripts/install_deps.sh and `make` and copying
# build/harness/salsa to /usr/local/bin. Replace `image:` below.
#
# backoffLimitPerIndex / maxFailedIndexes need Kubernetes 1.29+ (beta, on by
# default; 1.28 behind the JobBackoffLimitPerIndex feature gate). On older
# clusters drop both and use `backoffLimit` for the Job as a whole.
apiVersion: batch/v1
kind: Job
metadata:
  name: salsa-sweep
  labels:
    app: salsa-sweep
spec:
  completionMode: Indexed
  completions: 4            # N: plan.json's trial_count, one index per trial
  parallelism: 16           # pods at once
  backoffLimitPerIndex: 2   # retries per trial (index) before it counts as failed
  maxFailedIndexes: 2       # stop the Job once this many trials failed for good (at most completions)
  podFailurePolicy:
    rules:
      # Exit 2 is bad input (a plan or scenario salsa cannot read): retrying
      # will not help, so fail that index at once.
      - action: FailIndex
        onExitCodes:
          containerName: salsa
          operator: In
          values: [2]
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app: salsa-sweep
    spec:
      restartPolicy: Never  # required by backoffLimitPerIndex and podFailurePolicy
      containers:
        - name: salsa
          image: registry.example.com/salsa:latest   # your image with salsa on PATH
          # One thread per trial, as the one CPU requested below.
          command: ["salsa", "sweep", "run", "/sweep", "--trial-threads", "1"]
          # JOB_COMPLETION_INDEX is set by Kubernetes; salsa reads it.
          env:
            - name: CI              # plain log lines, no progress bars
              value: "1"
            - name: LP_NUM_THREADS  # one core per trial for the software renderer
              value: "1"
            - name: OMP_NUM_THREADS
              value: "1"
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              memory: 2Gi
          volumeMounts:
            - name: sweep
              mountPath: /sweep
      volumes:
        - name: sweep
          persistentVolumeClaim:
            claimName: salsa-sweep
