# Merges the shards of deploy/kubernetes/campaign-job.yaml once it has completed.
apiVersion: batch/v1
kind: Job
metadata:
  name: ftc-campaign-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: ftc-hil:latest
          command: ["ftc", "campaign", "merge", "/results/envelope",
                    "--out", "/results/envelope"]
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: ftc-results }
