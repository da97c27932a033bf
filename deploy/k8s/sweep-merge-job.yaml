# Merge a sweep that deploy/k8s/sweep-job.yaml ran: trials.csv, timing.csv,
# summary.json and junit.xml in /sweep. Apply it once that Job has finished
# (kubectl wait --for=condition=complete job/salsa-sweep, or condition=failed:
# merge reports the failed trials too). The pod exits 1 when a gate misses.
#   kubectl apply -f deploy/k8s/sweep-merge-job.yaml
#   kubectl wait --for=condition=complete --timeout=10m job/salsa-sweep-merge
#   kubectl logs job/salsa-sweep-merge
# The same pod with ["salsa", "sweep", "plan", "/sweep/spec/spec.yaml", "--out", "/sweep"]
# writes the plan, once the spec and its scenes are copied to /sweep/spec/.
apiVersion: batch/v1
kind: Job
metadata:
  name: salsa-sweep-merge
spec:
  backoffLimit: 0
  ttlSecondsAfterFinished: 86400
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: salsa
          image: registry.example.com/salsa:latest   # the image of sweep-job.yaml
          command: ["salsa", "sweep", "merge", "/sweep"]
          env:
            - name: CI
              value: "1"
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
          volumeMounts:
            - name: sweep
              mountPath: /sweep
      volumes:
        - name: sweep
          persistentVolumeClaim:
            claimName: salsa-sweep
