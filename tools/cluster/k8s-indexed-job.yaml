# A Monte Carlo study as a Kubernetes Indexed Job: one pod a shard (its index from
# JOB_COMPLETION_INDEX, the shard count given as --shards), writing to a shared volume, then a
# merge Job once the study Job has completed.
#
#   kubectl apply -f tools/cluster/k8s-indexed-job.yaml
#   kubectl wait --for=condition=complete job/narrows-mc --timeout=1h
#   kubectl apply -f tools/cluster/k8s-indexed-job.yaml -l stage=merge   # or the second document
#
# The image is any image with the narrows binary and the studies/ and fairways/ folders at
# /narrows (build it with `cargo build --release`); the volume claim `narrows-out` is storage
# every pod can write (ReadWriteMany). A retried pod skips a shard whose file exists.
apiVersion: batch/v1
kind: Job
metadata:
  name: narrows-mc
  labels: { app: narrows, stage: run }
spec:
  completionMode: Indexed
  completions: 200        # the number of shards
  parallelism: 50
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.org/narrows:latest
          workingDir: /narrows
          command: ["/narrows/narrows"]
          args: ["--threads", "2", "montecarlo", "studies/thesis-meeting.toml",
                 "--out", "/out/thesis-meeting", "--shards", "200"]
          resources:
            requests: { cpu: "2", memory: 1Gi }
            limits: { cpu: "2", memory: 2Gi }
          volumeMounts: [{ name: out, mountPath: /out }]
      volumes:
        - name: out
          persistentVolumeClaim: { claimName: narrows-out }
---
apiVersion: batch/v1
kind: Job
metadata:
  name: narrows-mc-merge
  labels: { app: narrows, stage: merge }
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.org/narrows:latest
          workingDir: /narrows
          command: ["/narrows/narrows"]
          args: ["merge", "/out/thesis-meeting", "--summarise"]
          volumeMounts: [{ name: out, mountPath: /out }]
      volumes:
        - name: out
          persistentVolumeClaim: { claimName: narrows-out }
