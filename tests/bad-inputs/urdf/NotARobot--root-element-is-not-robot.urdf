<model name="m"><link name="base"/></model>
