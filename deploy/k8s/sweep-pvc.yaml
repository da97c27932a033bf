# The shared sweep folder for deploy/k8s/sweep-job.yaml: every pod mounts it at
# /sweep, so it must be ReadWriteMany (NFS, CephFS, EFS, Azure Files,
# Filestore ...). Size: about 50 kB per trial with the default --keep report.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: salsa-sweep
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 10Gi
  # storageClassName: nfs-client   # a class that offers ReadWriteMany
